#include "hoikit/io/forces_csv.h"

#include <cmath>
#include <map>
#include <utility>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/csv.h"
#include "hoikit/io/file_storage.h"

namespace hoikit {

void WriteForcesCsv(const std::filesystem::path& path,
                    const std::vector<ForceReading>& readings) {
  CsvWriter csv({"step", "finger", "force_n"});
  std::map<std::pair<int, std::string>, bool> seen;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const ForceReading& r = readings[i];
    const std::string where = "reading " + std::to_string(i);
    if (r.step < 0 || !IsPlainName(r.finger) || !std::isfinite(r.force_n) ||
        !seen.emplace(std::make_pair(r.step, r.finger), true).second) {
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
  std::map<std::pair<int, std::string>, int> first_line;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    ForceReading& r = readings[row];
    r.step = table.Int(row, "step");
    if (r.step < 0) ThrowBadInput("steps are non-negative", table.Where(row, "step"));
    r.finger = table.String(row, "finger");
    if (!IsPlainName(r.finger)) {
      ThrowBadInput("'" + r.finger + "' is not a finger name", table.Where(row, "finger"),
                    "use the part names of markers/fingertips.csv");
    }
    r.force_n = table.Double(row, "force_n");
    const auto [it, inserted] =
        first_line.emplace(std::make_pair(r.step, r.finger), table.Line(row));
    if (!inserted) {
      ThrowBadInput("step " + std::to_string(r.step) + " of " + r.finger +
                        " given twice (first on line " + std::to_string(it->second) + ")",
                    table.Where(row, "step"));
    }
  }
  return readings;
}

}  // namespace hoikit
