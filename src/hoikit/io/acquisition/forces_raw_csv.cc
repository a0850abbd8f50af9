#include "hoikit/io/acquisition/forces_raw_csv.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace {

constexpr std::string_view kRawSuffix = "_raw";
constexpr double kMaxCount = 4095;  // 12-bit ADC

[[noreturn]] void RefuseToWrite(const std::filesystem::path& path, const std::string& what) {
  throw Error(ErrorKind::kInternal, "refusing to write " + what, {path.string()});
}

}  // namespace

void WriteRawForcesCsv(const std::filesystem::path& path,
                       const RawForceReadings& readings) {
  if (readings.sensors.empty()) RefuseToWrite(path, "raw forces without sensors");
  std::vector<std::string> header = {"step", "rotation_rad", "samples"};
  for (const std::string& sensor : readings.sensors) {
    if (!IsPlainName(sensor) ||
        std::count(readings.sensors.begin(), readings.sensors.end(), sensor) != 1) {
      RefuseToWrite(path, "sensor '" + sensor + "': not a plain name or listed twice");
    }
    header.push_back(sensor + std::string(kRawSuffix));
  }
  CsvWriter csv(header);
  csv.AddComment("FSR raw 12-bit ADC counts (0-4095) per rotation step, the mean of "
                 "`samples` readings; newtons in forces.csv.");
  csv.AddComment("rotation_rad: gripper rotation about its pronation axis (box y axis).");
  std::set<int> steps;
  for (const RawForceStep& s : readings.steps) {
    const std::string where = "step " + std::to_string(s.step);
    if (s.step < 0 || !steps.insert(s.step).second) {
      RefuseToWrite(path, where + ": negative or repeated");
    }
    if (s.raw_counts.size() != readings.sensors.size()) {
      RefuseToWrite(path, where + ": one count per sensor expected");
    }
    if (s.samples < 1) RefuseToWrite(path, where + ": no sample");
    if (!std::isfinite(s.rotation_rad) ||
        !std::all_of(s.raw_counts.begin(), s.raw_counts.end(),
                     [](double c) { return std::isfinite(c) && c >= 0 && c <= kMaxCount; })) {
      RefuseToWrite(path, where + ": a value is not finite or a count is out of range");
    }
    std::vector<std::string> row = {std::to_string(s.step), FormatDouble(s.rotation_rad),
                                    std::to_string(s.samples)};
    for (const double c : s.raw_counts) row.push_back(FormatDouble(c));
    csv.AddRow(row);
  }
  WriteFileAtomic(path, csv.str());
}

RawForceReadings ReadRawForcesCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"step", "rotation_rad", "samples"});
  RawForceReadings readings;
  std::vector<std::string> columns;
  for (const std::string& column : table.header()) {
    if (column == "step" || column == "rotation_rad" || column == "samples") continue;
    const std::string sensor = column.ends_with(kRawSuffix)
                                   ? column.substr(0, column.size() - kRawSuffix.size())
                                   : std::string();
    if (!IsPlainName(sensor)) {
      ThrowBadInput("unexpected column", {table.source(), table.header_line(), column},
                    "columns are step, rotation_rad, samples and <sensor>_raw per sensor");
    }
    readings.sensors.push_back(sensor);
    columns.push_back(column);
  }
  if (columns.empty()) {
    ThrowBadInput("no <sensor>_raw column", {table.source(), table.header_line()});
  }
  std::set<int> steps;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    RawForceStep s;
    s.step = table.Int(row, "step");
    if (s.step < 0 || !steps.insert(s.step).second) {
      ThrowBadInput("a step is negative or given twice", table.Where(row, "step"));
    }
    s.rotation_rad = table.Double(row, "rotation_rad");
    s.samples = table.Int(row, "samples");
    if (s.samples < 1) ThrowBadInput("at least one sample", table.Where(row, "samples"));
    for (const std::string& column : columns) {
      const double c = table.Double(row, column);
      if (c < 0 || c > kMaxCount) {
        ThrowBadInput("a 12-bit count is in [0, 4095]", table.Where(row, column));
      }
      s.raw_counts.push_back(c);
    }
    readings.steps.push_back(std::move(s));
  }
  return readings;
}

}  // namespace hoikit
