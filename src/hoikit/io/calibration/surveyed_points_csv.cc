#include "hoikit/io/calibration/surveyed_points_csv.h"

#include <string>
#include <unordered_map>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {
namespace {

// The id of `row`, checked non-negative and not yet used.
int ReadId(const CsvTable& table, std::size_t row, std::unordered_map<int, int>* first) {
  const int id = table.Int(row, "id");
  if (id < 0) {
    ThrowBadInput("point ids are non-negative, found " + std::to_string(id),
                  table.Where(row, "id"));
  }
  const auto [it, inserted] = first->emplace(id, table.Line(row));
  if (!inserted) {
    ThrowBadInput("duplicate point id " + std::to_string(id) + " (first used on line " +
                      std::to_string(it->second) + ")",
                  table.Where(row, "id"), "every point needs its own id");
  }
  return id;
}

void RequireRows(const CsvTable& table, const std::filesystem::path& path) {
  if (table.num_rows() == 0) {
    ThrowBadInput("the file has no points", {path.string(), table.header_line()});
  }
}

}  // namespace

std::vector<SurveyedPoint> ReadSurveyedPointsCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"id", "x", "y", "z"});
  RequireRows(table, path);
  std::unordered_map<int, int> first;
  std::vector<SurveyedPoint> points;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    SurveyedPoint p;
    p.id = ReadId(table, row, &first);
    p.in_world = Eigen::Vector3d(table.Double(row, "x"), table.Double(row, "y"),
                                 table.Double(row, "z"));
    points.push_back(p);
  }
  return points;
}

std::vector<PointAnnotation> ReadPointAnnotationsCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"id", "u", "v"});
  RequireRows(table, path);
  std::unordered_map<int, int> first;
  std::vector<PointAnnotation> annotations;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    PointAnnotation a;
    a.id = ReadId(table, row, &first);
    a.pixel = Eigen::Vector2d(table.Double(row, "u"), table.Double(row, "v"));
    annotations.push_back(a);
  }
  return annotations;
}

void WriteSurveyedPointsCsv(const std::filesystem::path& path,
                            const std::vector<SurveyedPoint>& points) {
  CsvWriter csv({"id", "x", "y", "z"});
  csv.AddComment("surveyed points: world frame, metres");
  for (const SurveyedPoint& p : points) {
    csv.AddRow({std::to_string(p.id), FormatDouble(p.in_world.x()),
                FormatDouble(p.in_world.y()), FormatDouble(p.in_world.z())});
  }
  WriteFileAtomic(path, csv.str());
}

void WritePointAnnotationsCsv(const std::filesystem::path& path,
                              const std::vector<PointAnnotation>& annotations) {
  CsvWriter csv({"id", "u", "v"});
  csv.AddComment("annotated pixels of surveyed points");
  for (const PointAnnotation& a : annotations) {
    csv.AddRow({std::to_string(a.id), FormatDouble(a.pixel.x()), FormatDouble(a.pixel.y())});
  }
  WriteFileAtomic(path, csv.str());
}

}  // namespace hoikit
