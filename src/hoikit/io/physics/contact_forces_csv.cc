#include "hoikit/io/physics/contact_forces_csv.h"

#include <cmath>
#include <utility>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/tracking/step_finger_key.h"

namespace hoikit {
namespace {

constexpr const char* kPoint[3] = {"px", "py", "pz"};
constexpr const char* kNormal[3] = {"nx", "ny", "nz"};
constexpr const char* kForce[3] = {"fx", "fy", "fz"};

Eigen::Vector3d ReadVector(const CsvTable& table, std::size_t row,
                           const char* const (&columns)[3]) {
  return {table.Double(row, columns[0]), table.Double(row, columns[1]),
          table.Double(row, columns[2])};
}

}  // namespace

void WriteContactForcesCsv(const std::filesystem::path& path,
                           const std::vector<ContactForceRow>& rows) {
  CsvWriter csv({"step", "finger", "px", "py", "pz", "nx", "ny", "nz", "fx", "fy", "fz",
                 "normal_n"});
  csv.AddComment(
      "True contact forces on the object (object frame): point p (m), inward normal n,");
  csv.AddComment(
      "force f (N, normal push plus friction). Static equilibrium: sum f = -m g and");
  csv.AddComment("sum (p - com) x f = 0 (src/hoikit/sim/grasp_forces.h).");
  StepFingerKeys keys;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ContactForceRow& r = rows[i];
    if (!r.point_in_object.allFinite() || !r.normal_in_object.allFinite() ||
        !r.force_in_object.allFinite() || !std::isfinite(r.normal_n) ||
        !keys.Add(r.step, r.finger)) {
      throw Error(ErrorKind::kInternal,
                  "refusing to write contact force " + std::to_string(i) + " (step " +
                      std::to_string(r.step) + ", '" + r.finger +
                      "'): a negative step, a bad finger name, a value that is not "
                      "finite or a (step, finger) given before",
                  {path.string(), 0, "step"});
    }
    std::vector<std::string> fields = {std::to_string(r.step), r.finger};
    for (const Eigen::Vector3d* v :
         {&r.point_in_object, &r.normal_in_object, &r.force_in_object}) {
      for (const double x : *v) fields.push_back(FormatDouble(x));
    }
    fields.push_back(FormatDouble(r.normal_n));
    csv.AddRow(fields);
  }
  WriteFileAtomic(path, csv.str());
}

std::vector<ContactForceRow> ReadContactForcesCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"step", "finger", "px", "py", "pz", "nx", "ny", "nz", "fx", "fy",
                        "fz", "normal_n"});
  std::vector<ContactForceRow> rows(table.num_rows());
  StepFingerKeys keys;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    ContactForceRow& r = rows[row];
    StepFinger key = keys.Read(table, row);
    r.step = key.step;
    r.finger = std::move(key.finger);
    r.point_in_object = ReadVector(table, row, kPoint);
    r.normal_in_object = ReadVector(table, row, kNormal);
    r.force_in_object = ReadVector(table, row, kForce);
    r.normal_n = table.Double(row, "normal_n");
  }
  return rows;
}

}  // namespace hoikit
