#include "hoikit/io/calibration/corners_csv.h"

#include <cmath>
#include <string>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {
namespace {

void CheckFinite(const Eigen::Vector2d& pixel, const std::filesystem::path& path,
                 std::size_t index) {
  if (!pixel.allFinite()) {
    throw Error(
        ErrorKind::kInternal,
        "refusing to write a non-finite pixel (entry " + std::to_string(index) + ")",
        {path.string(), 0, "x"});
  }
}

}  // namespace

void WriteMarkerCornersCsv(const std::filesystem::path& path,
                           const std::vector<MarkerCornerPx>& corners) {
  CsvWriter csv({"id", "corner", "x", "y"});
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const MarkerCornerPx& c = corners[i];
    CheckFinite(c.pixel, path, i);
    csv.AddRow({std::to_string(c.id), std::to_string(c.corner), FormatDouble(c.pixel.x()),
                FormatDouble(c.pixel.y())});
  }
  WriteFileAtomic(path, csv.str());
}

std::vector<MarkerCornerPx> ReadMarkerCornersCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"id", "corner", "x", "y"});
  std::vector<MarkerCornerPx> corners(table.num_rows());
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    MarkerCornerPx& c = corners[row];
    c.id = table.Int(row, "id");
    if (c.id < 0) ThrowBadInput("marker ids are non-negative", table.Where(row, "id"));
    c.corner = table.Int(row, "corner");
    if (c.corner < 0 || c.corner > 3) {
      ThrowBadInput("corner must be 0..3 (TL, TR, BR, BL)", table.Where(row, "corner"));
    }
    c.pixel = {table.Double(row, "x"), table.Double(row, "y")};
  }
  return corners;
}

void WriteBoardCornersCsv(const std::filesystem::path& path,
                          const std::vector<BoardCornerPx>& corners) {
  CsvWriter csv({"index", "x", "y"});
  for (std::size_t i = 0; i < corners.size(); ++i) {
    CheckFinite(corners[i].pixel, path, i);
    csv.AddRow({std::to_string(corners[i].index), FormatDouble(corners[i].pixel.x()),
                FormatDouble(corners[i].pixel.y())});
  }
  WriteFileAtomic(path, csv.str());
}

std::vector<BoardCornerPx> ReadBoardCornersCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"index", "x", "y"});
  std::vector<BoardCornerPx> corners(table.num_rows());
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    corners[row].index = table.Int(row, "index");
    if (corners[row].index < 0) {
      ThrowBadInput("corner indices are non-negative", table.Where(row, "index"));
    }
    corners[row].pixel = {table.Double(row, "x"), table.Double(row, "y")};
  }
  return corners;
}

}  // namespace hoikit
