// `hoikit calibrate --images left=... right=... --board chessboard:9x6:0.025` on
// OpenCV's 13-pair stereo sample (Debian's opencv-doc: left01..14.jpg, right01..14.jpg,
// no 10) against OpenCV's own recipe on the same files, timed in one process so the
// machine's load is the same for both. OpenCV's recipe, as its stereo_calib sample
// does it: cv::imread (grey), cv::findChessboardCorners (adaptive threshold, normalised
// image; once more on the image scaled up 2x when that fails), cv::cornerSubPix (11x11
// window, 30 iterations or 0.01 px), cv::calibrateCamera per camera, then
// cv::stereoCalibrate from those intrinsics (CALIB_USE_INTRINSIC_GUESS) on the pairs
// found in both. hoikit: the calibrate stage on the two folders (calibrate_images_stage.h:
// decoding, detection, intrinsics, the shared-board rig, the rig file), all cores.
// Alternating, `--repeat` times each; prints the medians, their ratio and both
// tools' RMS (hoikit's per camera alone, as `hoikit calibrate` reports it, and
// joint), as JSON, with where hoikit's time went (medians: detection with decoding,
// the cameras' intrinsics, the rest: the shared-board rig, its checks and the file;
// wall seconds) and the boards each detector found. The process start-up of the CLI
// (~0.4 s of CPU: 267 shared libraries, most of them OpenCV's dependencies) is not in
// it.
//
//   hoikit_calibrate_stereo_ratio_bench [--samples DIR] [--repeat N] [--detector NAME]
//
// DIR: the folder of the images (default /usr/share/doc/opencv-doc/examples/data, or
// $HOIKIT_OPENCV_SAMPLES).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <unistd.h>
#include <vector>

#include "bench_main.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/calibrate_images_stage.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

constexpr const char* kMoments[] = {"01", "02", "03", "04", "05", "06", "07",
                                    "08", "09", "11", "12", "13", "14"};
constexpr const char* kSides[] = {"left", "right"};

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct OpenCvResult {
  double rms_px[2] = {0, 0};  // calibrateCamera per camera
  double stereo_rms_px = 0;   // stereoCalibrate
  int pairs = 0;              // found in both images
};

// stereo_calib's detection of one image: the corners, empty when not found.
std::vector<cv::Point2f> OpenCvCorners(const cv::Mat& gray, const cv::Size& pattern) {
  std::vector<cv::Point2f> corners;
  for (int scale = 1; scale <= 2; ++scale) {
    cv::Mat search = gray;
    if (scale > 1) {
      cv::resize(gray, search, cv::Size(), scale, scale, cv::INTER_LINEAR_EXACT);
    }
    if (cv::findChessboardCorners(search, pattern, corners,
                                  cv::CALIB_CB_ADAPTIVE_THRESH |
                                      cv::CALIB_CB_NORMALIZE_IMAGE)) {
      for (cv::Point2f& p : corners) p *= 1.0f / static_cast<float>(scale);
      cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS,
                                        30, 0.01));
      return corners;
    }
  }
  return {};
}

OpenCvResult OpenCvRecipe(const fs::path& samples) {
  const cv::Size pattern(9, 6);
  constexpr float kSquareM = 0.025f;
  std::vector<cv::Point3f> board;
  for (int r = 0; r < pattern.height; ++r) {
    for (int c = 0; c < pattern.width; ++c) board.emplace_back(c * kSquareM, r * kSquareM, 0);
  }
  std::vector<std::vector<cv::Point2f>> points[2];
  cv::Size size;
  for (const char* moment : kMoments) {
    std::vector<cv::Point2f> found[2];
    for (int side = 0; side < 2; ++side) {
      const cv::Mat gray = cv::imread(
          (samples / (std::string(kSides[side]) + moment + ".jpg")).string(),
          cv::IMREAD_GRAYSCALE);
      size = gray.size();
      found[side] = OpenCvCorners(gray, pattern);
    }
    if (found[0].empty() || found[1].empty()) continue;
    for (int side = 0; side < 2; ++side) points[side].push_back(found[side]);
  }
  OpenCvResult result;
  result.pairs = static_cast<int>(points[0].size());
  const std::vector<std::vector<cv::Point3f>> object(points[0].size(), board);
  cv::Mat k[2], d[2];
  for (int side = 0; side < 2; ++side) {
    std::vector<cv::Mat> rvecs, tvecs;
    result.rms_px[side] =
        cv::calibrateCamera(object, points[side], size, k[side], d[side], rvecs, tvecs);
  }
  cv::Mat r, t, e, f;
  result.stereo_rms_px =
      cv::stereoCalibrate(object, points[0], points[1], k[0], d[0], k[1], d[1], size, r,
                          t, e, f, cv::CALIB_USE_INTRINSIC_GUESS);
  return result;
}

int Run(int argc, char** argv) {
  const char* env = std::getenv("HOIKIT_OPENCV_SAMPLES");
  fs::path samples = env ? fs::path(env) : fs::path("/usr/share/doc/opencv-doc/examples/data");
  int repeat = 3;
  CalibrateImagesOptions options;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--samples")) samples = argv[i + 1];
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--detector") &&
        !ParseChessboardDetector(argv[i + 1], &options.calibrate.detection.chessboard.detector)) {
      std::fprintf(stderr, "unknown detector %s\n", argv[i + 1]);
      return 2;
    }
  }
  if (!fs::exists(samples / "left01.jpg")) {
    std::fprintf(stderr, "no left01.jpg in %s (install opencv-doc)\n", samples.c_str());
    return 77;
  }
  // hoikit's input: one folder per camera, the files' own names.
  const fs::path root = fs::temp_directory_path() /
                        ("hoikit_calibrate_ratio_" + std::to_string(::getpid()));
  std::vector<CameraFolder> folders;
  for (const char* side : kSides) {
    fs::create_directories(root / side);
    for (const char* moment : kMoments) {
      const std::string name = std::string(side) + moment + ".jpg";
      fs::copy_file(samples / name, root / side / name, fs::copy_options::overwrite_existing);
    }
    folders.emplace_back(side, root / side);
  }
  const CalibrationBoard board = CalibrationBoard::Parse("chessboard:9x6:0.025");
  std::vector<double> opencv_s, hoikit_s, detect_s, intrinsics_s, rest_s;
  OpenCvResult reference;
  CalibrateImagesSummary summary;
  for (int r = 0; r < repeat; ++r) {
    double start = Now();
    reference = OpenCvRecipe(samples);
    opencv_s.push_back(Now() - start);
    start = Now();
    summary = CalibrateImageFolders(folders, board, root / "rig.yaml", options);
    hoikit_s.push_back(Now() - start);
    detect_s.push_back(summary.calibration.cameras.at(0).detect_s);
    intrinsics_s.push_back(summary.calibration.seconds - detect_s.back());
    rest_s.push_back(hoikit_s.back() - summary.calibration.seconds);
  }
  nlohmann::json out;
  out["samples"] = samples.string();
  out["repeat"] = repeat;
  out["detector"] = ToString(options.calibrate.detection.chessboard.detector);
  out["opencv_s"] = opencv_s;
  out["hoikit_s"] = hoikit_s;
  out["opencv_s_median"] = Median(opencv_s);
  out["hoikit_s_median"] = Median(hoikit_s);
  out["ratio_hoikit_to_opencv"] = Median(hoikit_s) / Median(opencv_s);
  out["hoikit_phases_s"] = {
      {"detection", Median(detect_s)},
      {"intrinsics", Median(intrinsics_s)},
      {"rig_and_file", Median(rest_s)}};
  out["opencv"] = {{"pairs", reference.pairs},
                   {"rms_px", {reference.rms_px[0], reference.rms_px[1]}},
                   {"stereo_rms_px", reference.stereo_rms_px}};
  for (const CameraCalibrationResult& c : summary.calibration.cameras) {
    nlohmann::json& j = out["hoikit"][c.name];
    j["ok"] = c.ok;
    j["views_used"] = c.intrinsics.views_used;
    j["rms_px_alone"] = c.alone ? c.alone->stats.rms_px : c.intrinsics.stats.rms_px;
    j["rms_px_joint"] = c.intrinsics.stats.rms_px;
    j["boards_by_classic"] = c.boards_by_classic;
    j["boards_by_sb"] = c.boards_by_sb;
  }
  out["hoikit"]["rig_ok"] = summary.has_board_rig && summary.board_rig.ok;
  std::printf("%s\n", out.dump(2).c_str());
  fs::remove_all(root);
  return 0;
}

}  // namespace
}  // namespace hoikit

int main(int argc, char** argv) {
  return hoikit::RunBenchmarkProgram(hoikit::Run, argc, argv);
}
