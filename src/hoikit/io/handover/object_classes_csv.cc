#include "hoikit/io/handover/object_classes_csv.h"

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {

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

}  // namespace hoikit
