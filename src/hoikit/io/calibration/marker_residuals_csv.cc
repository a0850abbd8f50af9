#include "hoikit/io/calibration/marker_residuals_csv.h"

#include <cmath>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/csv_keys.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace {

bool ValidFigure(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

std::filesystem::path MarkerResidualsCsvPath(const std::filesystem::path& results_dir) {
  return results_dir / "marker_residuals.csv";
}

void WriteMarkerResidualsCsv(const std::filesystem::path& path,
                             const std::vector<MarkerResidualsRow>& rows) {
  CsvWriter csv({"camera", "marker_id", "observations", "rejected", "rms_px", "max_px"});
  csv.AddComment(
      "Per camera and box marker at the located pose: inlier observations (images), "
      "observations rejected as outliers,");
  csv.AddComment(
      "and the RMS and largest corner reprojection error of the inlier observations "
      "(pixels; 0 without observations).");
  for (const MarkerResidualsRow& r : rows) {
    const MarkerResiduals& m = r.marker;
    if (!IsPlainName(r.camera) || m.id < 0 || m.observations < 0 || m.rejected < 0 ||
        !ValidFigure(m.rms_px) || !ValidFigure(m.max_px)) {
      throw Error(ErrorKind::kInternal,
                  "refusing to write marker " + std::to_string(m.id) + " of '" +
                      r.camera +
                      "': bad camera name, negative count or non-finite figure",
                  {path.string(), 0, "marker_id"});
    }
    csv.AddRow({r.camera, std::to_string(m.id), std::to_string(m.observations),
                std::to_string(m.rejected), FormatDouble(m.rms_px),
                FormatDouble(m.max_px)});
  }
  WriteFileAtomic(path, csv.str());
}

std::vector<MarkerResidualsRow> ReadMarkerResidualsCsv(
    const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns(
      {"camera", "marker_id", "observations", "rejected", "rms_px", "max_px"});
  std::vector<MarkerResidualsRow> rows(table.num_rows());
  NumberNameKeys keys;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    MarkerResidualsRow& r = rows[row];
    MarkerResiduals& m = r.marker;
    r.camera = table.String(row, "camera");
    if (!IsPlainName(r.camera)) {
      ThrowBadInput("'" + r.camera + "' is not a camera name",
                    table.Where(row, "camera"));
    }
    m.id = table.Int(row, "marker_id");
    if (m.id < 0)
      ThrowBadInput("marker ids are non-negative", table.Where(row, "marker_id"));
    for (const auto& [column, count] : {std::pair{"observations", &m.observations},
                                        std::pair{"rejected", &m.rejected}}) {
      *count = table.Int(row, column);
      if (*count < 0) ThrowBadInput("counts are non-negative", table.Where(row, column));
    }
    for (const auto& [column, figure] :
         {std::pair{"rms_px", &m.rms_px}, std::pair{"max_px", &m.max_px}}) {
      *figure = table.Double(row, column);
      if (*figure < 0.0)
        ThrowBadInput("pixels are non-negative", table.Where(row, column));
      if (m.observations == 0 && *figure != 0.0) {
        ThrowBadInput("a marker without observations has no residual",
                      table.Where(row, column));
      }
    }
    if (m.max_px < m.rms_px) {
      ThrowBadInput("the largest error is below the RMS", table.Where(row, "max_px"));
    }
    keys.Read(table, row, "marker_id", m.id, r.camera);
  }
  return rows;
}

}  // namespace hoikit
