#include "hoikit/io/handover/object_classes_csv.h"

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {

ObjectClasses DefaultObjectClasses() {
  // Typical sizes (metres): a coffee cup, a mug with its handle (along x), a 0.5 l
  // bottle, a 330 ml can, a small carton, a paperback, a compact camera, a sneaker
  // (its length along z, the front).
  return {{"cup", {0.085, 0.095, 0.085}},  {"mug", {0.12, 0.10, 0.085}},
          {"bottle", {0.07, 0.22, 0.07}},  {"can", {0.066, 0.123, 0.066}},
          {"box", {0.15, 0.10, 0.08}},     {"book", {0.13, 0.20, 0.03}},
          {"camera", {0.12, 0.08, 0.07}},  {"shoe", {0.10, 0.11, 0.28}}};
}

ObjectClasses ReadObjectClassesCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"class", "size_x_m", "size_y_m", "size_z_m"});
  ObjectClasses classes;
  for (std::size_t r = 0; r < table.num_rows(); ++r) {
    const std::string& name = table.String(r, "class");
    if (name.empty()) ThrowBadInput("empty class name", table.Where(r, "class"));
    Eigen::Vector3d size;
    const char* columns[3] = {"size_x_m", "size_y_m", "size_z_m"};
    for (int a = 0; a < 3; ++a) {
      size[a] = table.Double(r, columns[a]);
      if (!(size[a] > 0.0)) {
        ThrowBadInput("not a positive size", table.Where(r, columns[a]),
                      "box extents in metres, e.g. 0.085");
      }
    }
    if (!classes.emplace(name, size).second) {
      ThrowBadInput("class '" + name + "' given twice", table.Where(r, "class"));
    }
  }
  if (classes.empty()) ThrowBadInput("no object classes", {path.string()});
  return classes;
}

void WriteObjectClassesCsv(const std::filesystem::path& path, const ObjectClasses& classes) {
  CsvWriter writer({"class", "size_x_m", "size_y_m", "size_z_m"});
  writer.AddComment("hoikit object classes: box extents in the object frame (+y up), metres");
  for (const auto& [name, size] : classes) {
    writer.AddRow({name, FormatDouble(size.x()), FormatDouble(size.y()),
                   FormatDouble(size.z())});
  }
  WriteFileAtomic(path, writer.str());
}

std::string ObjectClassList(const ObjectClasses& classes) {
  std::string list;
  for (const auto& [name, size] : classes) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace hoikit
