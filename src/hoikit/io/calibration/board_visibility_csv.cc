#include "hoikit/io/calibration/board_visibility_csv.h"

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/csv_keys.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/session/session.h"

namespace hoikit {

void WriteBoardVisibilityCsv(const std::filesystem::path& path,
                             const std::vector<BoardVisibilityRow>& rows) {
  CsvWriter csv({"moment", "camera", "target", "corners_visible", "full_view"});
  csv.AddComment(
      "Per moment and camera: the camera a coverage moment was placed for (empty for a "
      "shared moment),");
  csv.AddComment(
      "the board corners visible in the image, and 1 when the whole board is in view.");
  for (const BoardVisibilityRow& r : rows) {
    if (r.moment < 0 || r.corners_visible < 0 || !IsPlainName(r.camera) ||
        (!r.target.empty() && !IsPlainName(r.target))) {
      throw Error(ErrorKind::kInternal,
                  "refusing to write moment " + std::to_string(r.moment) + " of '" +
                      r.camera + "': negative count or bad camera name",
                  {path.string(), 0, "moment"});
    }
    csv.AddRow({IndexName(r.moment), r.camera, r.target,
                std::to_string(r.corners_visible), r.full_view ? "1" : "0"});
  }
  WriteFileAtomic(path, csv.str());
}

std::vector<BoardVisibilityRow> ReadBoardVisibilityCsv(
    const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"moment", "camera", "target", "corners_visible", "full_view"});
  std::vector<BoardVisibilityRow> rows(table.num_rows());
  NumberNameKeys keys;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    BoardVisibilityRow& r = rows[row];
    r.moment = table.Int(row, "moment");
    if (r.moment < 0)
      ThrowBadInput("moments are non-negative", table.Where(row, "moment"));
    r.camera = table.String(row, "camera");
    if (!IsPlainName(r.camera)) {
      ThrowBadInput("'" + r.camera + "' is not a camera name",
                    table.Where(row, "camera"));
    }
    r.target = table.String(row, "target");
    if (!r.target.empty() && !IsPlainName(r.target)) {
      ThrowBadInput("'" + r.target + "' is not a camera name",
                    table.Where(row, "target"));
    }
    r.corners_visible = table.Int(row, "corners_visible");
    if (r.corners_visible < 0) {
      ThrowBadInput("counts are non-negative", table.Where(row, "corners_visible"));
    }
    const int full = table.Int(row, "full_view");
    if (full != 0 && full != 1) {
      ThrowBadInput("expected 0 or 1", table.Where(row, "full_view"));
    }
    r.full_view = full == 1;
    keys.Read(table, row, "moment", r.moment, r.camera);
  }
  return rows;
}

}  // namespace hoikit
