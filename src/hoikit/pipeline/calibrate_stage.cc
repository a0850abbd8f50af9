#include "hoikit/pipeline/calibrate_stage.h"
#include "hoikit/io/base/image_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/progress.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/camera_choice.h"
#include "hoikit/pipeline/image_heap.h"
#include "hoikit/pipeline/stage_clock.h"
#include "hoikit/pipeline/summary_text.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

struct ImageDetection {
  bool readable = false;
  std::string problem;                // why it was not readable
  std::vector<std::string> warnings;  // the decoder's, for a readable image
  cv::Size size;
  std::optional<BoardCorners> corners;
  ChessboardOutcome chessboard;  // what the chessboard detectors did
};

ImageDetection DetectInFile(const fs::path& path, const CalibrationBoard& board,
                            const BoardDetectionOptions& options) {
  ImageDetection detection;
  DecodedImage decoded = DecodeImageFile(path, ImageColour::kGray);
  const cv::Mat& gray = decoded.image;
  if (gray.empty()) {
    detection.problem = "cannot be decoded: " + decoded.problem;
    return detection;
  }
  detection.readable = true;
  detection.warnings = std::move(decoded.warnings);
  detection.size = gray.size();
  BoardOutcome outcome = DetectBoardOutcome(gray, board, options);
  detection.corners = std::move(outcome.corners);
  detection.chessboard = outcome.chessboard;
  return detection;
}

// Every image of every camera, in parallel, in batches per camera whose detector
// chessboard_detector_choice.h picks from the camera's earlier batches.
std::vector<std::vector<ImageDetection>> DetectInCameras(
    const std::vector<std::pair<std::string, std::vector<fs::path>>>& cameras,
    const CalibrationBoard& board, const BoardDetectionOptions& options,
    std::vector<ChessboardDetectorChoice>* choices) {
  std::vector<std::vector<ImageDetection>> detections(cameras.size());
  std::size_t total = 0;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    detections[c].resize(cameras[c].second.size());
    total += cameras[c].second.size();
    choices->emplace_back(board.chessboard() ? options.chessboard.detector
                                             : ChessboardDetector::kSectorBased,
                          options.chessboard_choice);
  }
  Progress progress("boards", total);
  std::vector<std::size_t> next(cameras.size(), 0);
  for (;;) {
    std::vector<std::pair<std::size_t, std::size_t>> jobs;  // (camera, image)
    std::vector<BoardDetectionOptions> batch_options(cameras.size(), options);
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      const std::size_t n = (*choices)[c].NextBatch(cameras[c].second.size() - next[c]);
      for (std::size_t i = next[c]; i < next[c] + n; ++i) jobs.emplace_back(c, i);
      batch_options[c].chessboard.detector = (*choices)[c].Current();
    }
    if (jobs.empty()) break;
    ParallelFor(0, jobs.size(), [&](std::size_t j) {
      const auto [c, i] = jobs[j];
      detections[c][i] = DetectInFile(cameras[c].second[i], board, batch_options[c]);
      progress.Tick();
    });
    for (const auto& [c, i] : jobs) {  // in each camera's image order
      (*choices)[c].Record(detections[c][i].chessboard);
      next[c] = i + 1;
    }
  }
  return detections;
}

// When the board is never found, looks for a board of a neighbouring size in a few
// images, so the message can say what the images show.
std::string GuessBoardSize(const std::vector<fs::path>& images, const Chessboard& board) {
  int tried = 0;
  for (const fs::path& path : images) {
    cv::Mat gray = DecodeImageFile(path, ImageColour::kGray).image;
    if (gray.empty()) continue;
    const double scale = std::min(1.0, 1000.0 / gray.cols);
    if (scale < 1.0) cv::resize(gray, gray, cv::Size(), scale, scale, cv::INTER_AREA);
    for (int dc = -2; dc <= 2; ++dc) {
      for (int dr = -2; dr <= 2; ++dr) {
        const int cols = board.cols + dc, rows = board.rows + dr;
        if ((dc == 0 && dr == 0) || cols < 3 || rows < 3) continue;
        std::vector<cv::Point2f> corners;
        if (cv::findChessboardCorners(gray, cv::Size(cols, rows), corners,
                                      cv::CALIB_CB_ADAPTIVE_THRESH |
                                          cv::CALIB_CB_NORMALIZE_IMAGE |
                                          cv::CALIB_CB_FAST_CHECK)) {
          return std::to_string(cols) + "x" + std::to_string(rows);
        }
      }
    }
    if (++tried == 2) break;
  }
  return {};
}

void Finish(const CalibrationBoard& board, const CalibrateOptions& options,
            const std::vector<ImageDetection>& detections,
            CameraCalibrationResult* result) {
  const auto start = std::chrono::steady_clock::now();
  cv::Size size;
  std::vector<BoardView> views;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const ImageDetection& d = detections[i];
    const std::string file = result->images[i].filename().string();
    result->corners.emplace_back();
    result->corner_ids.emplace_back();
    if (!d.readable) {
      result->unreadable.push_back(file + ": " + d.problem);
      continue;
    }
    for (const std::string& warning : d.warnings) {
      result->decode_warnings.push_back(file + ": " + warning);
    }
    if (size.area() == 0) size = d.size;
    if (d.size != size) {
      result->unreadable.push_back(file + ": size " + std::to_string(d.size.width) + "x" +
                                   std::to_string(d.size.height) + " differs from " +
                                   std::to_string(size.width) + "x" +
                                   std::to_string(size.height));
      continue;
    }
    if (!d.corners) {
      result->board_not_found.push_back(file);
      continue;
    }
    result->corners.back() = d.corners->pixels;
    result->corner_ids.back() = d.corners->ids;
    BoardView& view = views.emplace_back();
    view.name = file;
    view.pixels = d.corners->pixels;
    for (const int id : d.corners->ids) view.points_in_board.push_back(board.CornerInBoard(id));
  }
  if (size.area() == 0) {
    result->failure = result->images.empty() ? "no images" : "no readable image";
    return;
  }
  const Chessboard* chessboard = board.chessboard();
  const std::string size_hint =
      chessboard ? "wrong COLSxROWS? they count inner corners (squares - 1 per side)"
                 : "wrong board? check --board (its kind, size and dictionary)";
  if (views.empty()) {
    if (chessboard) {
      result->failure = "the " + std::to_string(chessboard->cols) + "x" +
                        std::to_string(chessboard->rows) +
                        " chessboard was not found in any of the " +
                        std::to_string(result->images.size()) + " images";
    } else {
      result->failure = "the " + board.Description() + " " + board.ToString() +
                        " was not found (at least " +
                        std::to_string(options.detection.min_corners) +
                        " corners) in any of the " +
                        std::to_string(result->images.size()) + " images";
    }
    result->hint = size_hint;
    const std::string guess = chessboard ? GuessBoardSize(result->images, *chessboard) : "";
    if (!guess.empty())
      result->hint += "; the images show a board with " + guess + " inner corners";
    return;
  }
  IntrinsicsOptions intrinsics = options.intrinsics;
  const auto model = options.model_by_camera.find(result->name);
  if (model != options.model_by_camera.end()) intrinsics.model = model->second;
  try {
    result->intrinsics = CalibrateIntrinsics(views, size.width, size.height, intrinsics);
    result->ok = true;
  } catch (const Error& e) {
    result->failure = e.message();
    result->hint = e.hint();
    // A wrong board size still matches a part of the board now and then: when the
    // board was missing from at least 80 % of the readable images, the size is the
    // likelier mistake.
    const std::size_t readable = result->board_not_found.size() + views.size();
    if (5 * result->board_not_found.size() >= 4 * readable) {
      result->hint = size_hint + (result->hint.empty() ? "" : "; or " + result->hint);
    }
  }
  result->solve_s = SecondsSince(start);
}

}  // namespace

void CalibrateOptions::Check() const {
  intrinsics.Check();
  detection.Check();
}

int CalibrateSummary::NumFailed() const {
  return static_cast<int>(
      std::count_if(cameras.begin(), cameras.end(), [](const auto& c) { return !c.ok; }));
}

std::string CalibrateSummary::BriefReport() const {
  CameraTally tally;
  int views_used = 0, views_rejected = 0;
  for (const CameraCalibrationResult& c : cameras) {
    if (!c.ok) {
      tally.AddFailed(c.name, c.failure);
      continue;
    }
    tally.AddOk(c.intrinsics.stats.rms_px);
    views_used += c.intrinsics.views_used;
    views_rejected += c.intrinsics.views_rejected;
  }
  std::string report =
      fmt::format("Calibrate: {} of {} cameras calibrated", tally.ok, cameras.size());
  if (tally.ok > 0) {
    report += fmt::format(" from {} views ({} rejected), reprojection RMS {}", views_used,
                          views_rejected, tally.Range("px"));
  }
  return report + tally.FailedClause() + fmt::format("; {:.2f} s.", seconds);
}

CalibrateSummary CalibrateCameras(
    const std::vector<std::pair<std::string, std::vector<fs::path>>>& cameras,
    const CalibrationBoard& board, const CalibrateOptions& options) {
  options.Check();
  board.Check();
  RetainFreedImageMemory();  // a board detection per image (image_heap.h)
  std::vector<std::string> names;
  for (const auto& camera : cameras) names.push_back(camera.first);
  for (const auto& [camera, model] : options.model_by_camera) {
    RequireKnownCamera(camera, names, "the cameras calibrated",
                       "CalibrateOptions::model_by_camera");
  }
  const auto start = std::chrono::steady_clock::now();
  const double start_cpu = ProcessCpuSeconds();
  std::vector<ChessboardDetectorChoice> choices;
  const std::vector<std::vector<ImageDetection>> detections =
      DetectInCameras(cameras, board, options.detection, &choices);
  const double detect_s = SecondsSince(start);
  CalibrateSummary summary;
  summary.detect_cpu_s = ProcessCpuSeconds() - start_cpu;
  summary.cameras.resize(cameras.size());
  ParallelFor(0, cameras.size(), [&](std::size_t c) {
    CameraCalibrationResult& result = summary.cameras[c];
    result.name = cameras[c].first;
    result.images = cameras[c].second;
    result.detect_s = detect_s;
    for (const ImageDetection& d : detections[c]) {
      if (d.chessboard.found_by == ChessboardDetector::kClassic) ++result.boards_by_classic;
      if (d.chessboard.found_by == ChessboardDetector::kSectorBased) ++result.boards_by_sb;
    }
    result.detector_switched = choices[c].Switched();
    Finish(board, options, detections[c], &result);
  });
  summary.seconds = SecondsSince(start);
  summary.cpu_s = ProcessCpuSeconds() - start_cpu;
  return summary;
}

CameraCalibrationResult CalibrateCameraImages(const std::string& name,
                                              const std::vector<fs::path>& images,
                                              const CalibrationBoard& board,
                                              const CalibrateOptions& options) {
  return CalibrateCameras({{name, images}}, board, options).cameras[0];
}

std::vector<fs::path> ListImages(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    ThrowIo("image folder does not exist", {dir.string()});
  }
  static const std::set<std::string> kExtensions = {".png", ".jpg",  ".jpeg",
                                                    ".tif", ".tiff", ".bmp"};
  std::vector<fs::path> images;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (kExtensions.count(ext)) images.push_back(it->path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

ReprojectionStats ToReprojectionStats(const ErrorStats& e) {
  ReprojectionStats stats;
  static_cast<ErrorStats&>(stats) = e;
  return stats;
}

CalibrationStats ToCalibrationStats(const CameraCalibrationResult& result) {
  CalibrationStats stats;
  stats.reprojection = ToReprojectionStats(result.intrinsics.stats);
  stats.views_used = result.intrinsics.views_used;
  stats.coverage = result.intrinsics.coverage.fraction;
  std::map<std::string, const ViewResult*> by_name;
  for (const ViewResult& v : result.intrinsics.views) by_name[v.name] = &v;
  for (const fs::path& image : result.images) {
    CalibrationView view;
    view.name = image.filename().string();
    const auto it = by_name.find(view.name);
    if (it != by_name.end()) {
      view.used = it->second->used;
      view.rms_px = it->second->rms_px;
      view.num_corners = it->second->num_points;
      view.reject_reason = it->second->reject_reason;
    } else {
      view.used = false;
      view.reject_reason = "board not found or image unreadable";
    }
    stats.views_rejected += !view.used;
    stats.views.push_back(view);
  }
  return stats;
}

CalibrateSummary CalibrateSession(const fs::path& session,
                                  const CalibrateOptions& options) {
  const SessionLayout layout(session);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  std::vector<std::pair<std::string, std::vector<fs::path>>> cameras;
  for (const std::string& name : spec.cameras) {
    cameras.emplace_back(name, layout.ListCalibImages(name));
  }
  CalibrateSummary summary = CalibrateCameras(cameras, spec.board, options);
  for (CameraCalibrationResult& result : summary.cameras) {
    for (std::size_t i = 0; i < result.images.size(); ++i) {
      if (result.corners[i].empty()) continue;
      std::vector<BoardCornerPx> corners;
      for (std::size_t k = 0; k < result.corners[i].size(); ++k) {
        corners.push_back({result.corner_ids[i][k], result.corners[i][k]});
      }
      WriteBoardCornersCsv(layout.root / "results" / "calib" / result.name /
                               (result.images[i].stem().string() + ".csv"),
                           corners);
    }
    if (!result.ok) continue;
    result.output = layout.Results().Intrinsics(result.name);
    const CalibrationStats stats = ToCalibrationStats(result);
    WriteIntrinsicsYaml(result.output, result.intrinsics.camera, &stats,
                        &result.intrinsics.params_covariance);
  }
  return summary;
}

}  // namespace hoikit
