#include "hoikit/io/physics/forces_csv.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <set>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace {

constexpr std::string_view kForceSuffix = "_n";

[[noreturn]] void RefuseToWrite(const std::filesystem::path& path,
                                const std::string& what) {
  throw Error(ErrorKind::kInternal, "refusing to write " + what, {path.string()});
}

}  // namespace

double ForceReadings::Force(std::size_t row, const std::string& finger) const {
  const auto it = std::find(fingers.begin(), fingers.end(), finger);
  assert(it != fingers.end());
  return steps[row].force_n[it - fingers.begin()];
}

void WriteForcesCsv(const std::filesystem::path& path, const ForceReadings& readings) {
  if (readings.fingers.empty()) RefuseToWrite(path, "forces without fingers");
  std::vector<std::string> header = {"step", "rotation_rad"};
  for (const std::string& finger : readings.fingers) {
    if (!IsPlainName(finger) ||
        std::count(readings.fingers.begin(), readings.fingers.end(), finger) != 1) {
      RefuseToWrite(path, "finger '" + finger + "': not a plain name or listed twice");
    }
    header.push_back(finger + std::string(kForceSuffix));
  }
  CsvWriter csv(header);
  csv.AddComment(
      "Fingertip force sensor readings per rotation step (FSR, newtons, range 0-10 N).");
  csv.AddComment("rotation_rad: gripper rotation about its pronation axis (box y axis).");
  std::set<int> steps;
  for (const ForceStep& s : readings.steps) {
    const std::string where = "step " + std::to_string(s.step);
    if (s.step < 0 || !steps.insert(s.step).second) {
      RefuseToWrite(path, where + ": negative or repeated");
    }
    if (s.force_n.size() != readings.fingers.size()) {
      RefuseToWrite(path, where + ": one force per finger expected");
    }
    if (!std::isfinite(s.rotation_rad) ||
        !std::all_of(s.force_n.begin(), s.force_n.end(),
                     [](double f) { return std::isfinite(f); })) {
      RefuseToWrite(path, where + ": a value is not finite");
    }
    std::vector<std::string> row = {std::to_string(s.step), FormatDouble(s.rotation_rad)};
    for (const double f : s.force_n) row.push_back(FormatDouble(f));
    csv.AddRow(row);
  }
  WriteFileAtomic(path, csv.str());
}

ForceReadings ReadForcesCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"step", "rotation_rad"});
  ForceReadings readings;
  std::vector<std::string> columns;
  for (const std::string& column : table.header()) {
    if (column == "step" || column == "rotation_rad") continue;
    const std::size_t n = column.size();
    const std::string finger = n > kForceSuffix.size()
                                   ? column.substr(0, n - kForceSuffix.size())
                                   : std::string();
    if (!column.ends_with(kForceSuffix) || !IsPlainName(finger)) {
      ThrowBadInput("unexpected column", {table.source(), table.header_line(), column},
                    "columns are step, rotation_rad and <finger>_n per fingertip");
    }
    readings.fingers.push_back(finger);
    columns.push_back(column);
  }
  if (columns.empty()) {
    ThrowBadInput("no <finger>_n column", {table.source(), table.header_line()},
                  "add one force column per fingertip, e.g. thumb_n");
  }
  std::map<int, int> first_line;  // step -> line
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    ForceStep s;
    s.step = table.Int(row, "step");
    if (s.step < 0) ThrowBadInput("steps are non-negative", table.Where(row, "step"));
    const auto [it, inserted] = first_line.emplace(s.step, table.Line(row));
    if (!inserted) {
      ThrowBadInput("step " + std::to_string(s.step) + " given twice (first on line " +
                        std::to_string(it->second) + ")",
                    table.Where(row, "step"));
    }
    s.rotation_rad = table.Double(row, "rotation_rad");
    for (const std::string& column : columns)
      s.force_n.push_back(table.Double(row, column));
    readings.steps.push_back(std::move(s));
  }
  return readings;
}

}  // namespace hoikit
