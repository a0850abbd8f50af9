#include "hoikit/report/html_corner_errors.h"

#include <algorithm>
#include <map>
#include <system_error>
#include <utility>

#include "hoikit/io/calibration/corners_csv.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

bool IsFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// The chessboard corner files of one folder, sorted by name.
std::vector<fs::path> CsvFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".csv" && IsFile(it->path())) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

CameraCorners ReadCameraCorners(const SessionLayout& layout, const std::string& camera) {
  CameraCorners out;
  for (const fs::path& detected : CsvFiles(layout.root / "results" / "calib" / camera)) {
    const std::vector<BoardCornerPx> corners = ReadBoardCornersCsv(detected);
    for (const BoardCornerPx& c : corners) out.calib_detected.push_back(c.pixel);
    const fs::path truth_path =
        layout.root / "ground_truth" / "calib" / camera / detected.filename();
    if (!IsFile(truth_path)) continue;
    std::map<int, Eigen::Vector2d> truth;
    for (const BoardCornerPx& c : ReadBoardCornersCsv(truth_path)) truth[c.index] = c.pixel;
    for (const BoardCornerPx& c : corners) {
      if (const auto it = truth.find(c.index); it != truth.end())
        out.calib_error_px.push_back(c.pixel - it->second);
    }
  }
  for (const int step : layout.ListSteps()) {
    const fs::path detected =
        layout.root / "results" / "capture" / StepName(step) / (camera + ".csv");
    const fs::path truth_path = layout.TrueCaptureCorners(step, camera);
    if (!IsFile(detected) || !IsFile(truth_path)) continue;
    std::map<std::pair<int, int>, Eigen::Vector2d> truth;
    for (const MarkerCornerPx& c : ReadMarkerCornersCsv(truth_path))
      truth[{c.id, c.corner}] = c.pixel;
    for (const MarkerCornerPx& c : ReadMarkerCornersCsv(detected)) {
      if (const auto it = truth.find({c.id, c.corner}); it != truth.end())
        out.marker_error_px.push_back(c.pixel - it->second);
    }
  }
  return out;
}

}  // namespace hoikit
