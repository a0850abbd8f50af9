#include "hoikit/io/physics/forces_csv.h"

#include <cmath>
#include <utility>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/tracking/step_finger_key.h"

namespace hoikit {

void WriteForcesCsv(const std::filesystem::path& path,
                    const std::vector<ForceReading>& readings) {
  CsvWriter csv({"step", "finger", "force_n"});
  StepFingerKeys keys;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const ForceReading& r = readings[i];
    const std::string where = "reading " + std::to_string(i);
    if (!std::isfinite(r.force_n) || !keys.Add(r.step, r.finger)) {
      throw Error(ErrorKind::kInternal,
                  "refusing to write " + where +
                      ": negative step, bad finger name, non-finite force or repeated "
                      "(step, finger)",
                  {path.string(), 0, "step"});
    }
    csv.AddRow({std::to_string(r.step), r.finger, FormatDouble(r.force_n)});
  }
  WriteFileAtomic(path, csv.str());
}

std::vector<ForceReading> ReadForcesCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"step", "finger", "force_n"});
  std::vector<ForceReading> readings(table.num_rows());
  StepFingerKeys keys;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    ForceReading& r = readings[row];
    StepFinger key = keys.Read(table, row);
    r.step = key.step;
    r.finger = std::move(key.finger);
    r.force_n = table.Double(row, "force_n");
  }
  return readings;
}

}  // namespace hoikit
