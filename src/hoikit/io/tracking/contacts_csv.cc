#include "hoikit/io/tracking/contacts_csv.h"

#include <utility>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/tracking/step_finger_key.h"

namespace hoikit {
namespace {

const std::vector<std::string> kColumns = {"step", "finger", "px", "py",         "pz",
                                           "nx",   "ny",     "nz", "num_cameras"};

}  // namespace

void WriteContactsCsv(const std::filesystem::path& path,
                      const std::vector<ContactRow>& rows) {
  CsvWriter csv(kColumns);
  csv.AddComment(
      "fingertip contact points and normals (into the object), object frame, metres");
  StepFingerKeys keys;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ContactRow& r = rows[i];
    if (!r.point_in_object.allFinite() || !r.normal_in_object.allFinite() ||
        r.num_cameras < 0 || !keys.Add(r.step, r.finger)) {
      throw Error(ErrorKind::kInternal,
                  "refusing to write contact " + std::to_string(i) +
                      ": negative step, bad finger name, non-finite value or repeated "
                      "(step, finger)",
                  {path.string(), 0, "step"});
    }
    std::vector<std::string> fields = {std::to_string(r.step), r.finger};
    for (int k = 0; k < 3; ++k) fields.push_back(FormatDouble(r.point_in_object[k]));
    for (int k = 0; k < 3; ++k) fields.push_back(FormatDouble(r.normal_in_object[k]));
    fields.push_back(std::to_string(r.num_cameras));
    csv.AddRow(fields);
  }
  WriteFileAtomic(path, csv.str());
}

std::vector<ContactRow> ReadContactsCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"step", "finger", "px", "py", "pz", "nx", "ny", "nz"});
  std::vector<ContactRow> rows(table.num_rows());
  StepFingerKeys keys;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    ContactRow& r = rows[row];
    StepFinger key = keys.Read(table, row);
    r.step = key.step;
    r.finger = std::move(key.finger);
    const char* p[3] = {"px", "py", "pz"};
    const char* n[3] = {"nx", "ny", "nz"};
    for (int k = 0; k < 3; ++k) {
      r.point_in_object[k] = table.Double(row, p[k]);
      r.normal_in_object[k] = table.Double(row, n[k]);
    }
    if (table.HasColumn("num_cameras")) r.num_cameras = table.Int(row, "num_cameras");
  }
  return rows;
}

}  // namespace hoikit
