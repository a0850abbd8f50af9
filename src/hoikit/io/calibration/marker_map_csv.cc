#include "hoikit/io/calibration/marker_map_csv.h"

#include <array>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace {

// x0,y0,z0,...,x3,y3,z3 in corner order.
const std::array<std::string, 12>& CornerColumns() {
  static const std::array<std::string, 12> columns = [] {
    std::array<std::string, 12> c;
    for (int corner = 0; corner < 4; ++corner) {
      c[corner * 3 + 0] = "x" + std::to_string(corner);
      c[corner * 3 + 1] = "y" + std::to_string(corner);
      c[corner * 3 + 2] = "z" + std::to_string(corner);
    }
    return c;
  }();
  return columns;
}

}  // namespace

MarkerMap ReadMarkerMapCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"id"});
  for (const std::string& column : CornerColumns()) table.RequireColumns({column});
  const bool has_part = table.HasColumn("part");

  MarkerMap map;
  std::unordered_map<int, int> first_line;  // id -> line of its first row
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    Marker marker;
    marker.id = table.Int(row, "id");
    if (marker.id < 0) {
      ThrowBadInput("marker ids are non-negative, found " + std::to_string(marker.id),
                    table.Where(row, "id"));
    }
    if (has_part) {
      marker.part = table.String(row, "part");
      if (marker.part.empty()) {
        ThrowBadInput("empty part name", table.Where(row, "part"),
                      "every row of a multi-part map names its part (e.g. thumb)");
      }
      if (!IsPlainName(marker.part)) {
        // A part names a frame in the pose files and the meshes' file names.
        ThrowBadInput("part name '" + marker.part + "' is not a plain name",
                      table.Where(row, "part"),
                      "letters, digits, _ and -, starting with a letter or _ (e.g. "
                      "thumb_tip)");
      }
    }
    const auto& columns = CornerColumns();
    for (int corner = 0; corner < 4; ++corner) {
      for (int axis = 0; axis < 3; ++axis) {
        marker.corners_in_body[corner][axis] =
            table.Double(row, columns[corner * 3 + axis]);
      }
    }
    const auto [it, inserted] = first_line.emplace(marker.id, table.Line(row));
    if (!inserted) {
      ThrowBadInput("duplicate marker id " + std::to_string(marker.id) +
                        " (first used on line " + std::to_string(it->second) + ")",
                    table.Where(row, "id"), "every marker of a map needs its own id");
    }
    map.Add(std::move(marker));
  }
  if (map.empty()) {
    ThrowBadInput("the marker map has no markers", {path.string(), table.header_line()});
  }
  return map;
}

void WriteMarkerMapCsv(const std::filesystem::path& path, const MarkerMap& map) {
  bool any_part = false, all_parts = true;
  for (const Marker& m : map) {
    any_part = any_part || !m.part.empty();
    all_parts = all_parts && !m.part.empty();
  }
  if (any_part && !all_parts) {
    throw Error(ErrorKind::kInternal,
                "refusing to write a map where only some markers have a part",
                {path.string(), 0, "part"});
  }
  std::vector<std::string> header;
  if (any_part) header.push_back("part");
  header.push_back("id");
  for (const std::string& column : CornerColumns()) header.push_back(column);
  CsvWriter csv(header);
  for (const Marker& m : map) {
    std::vector<std::string> fields;
    if (any_part) fields.push_back(m.part);
    fields.push_back(std::to_string(m.id));
    for (const Eigen::Vector3d& corner : m.corners_in_body) {
      for (int axis = 0; axis < 3; ++axis) {
        if (!std::isfinite(corner[axis])) {
          throw Error(
              ErrorKind::kInternal,
              "refusing to write a non-finite corner of marker " + std::to_string(m.id),
              {path.string(), 0, "id"});
        }
        fields.push_back(FormatDouble(corner[axis]));
      }
    }
    csv.AddRow(fields);
  }
  WriteFileAtomic(path, csv.str());
}

}  // namespace hoikit
