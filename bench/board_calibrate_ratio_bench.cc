// `hoikit calibrate --images cam0=... cam3=... --board SPEC` on the synthetic 4-camera
// 1280x720 set of the ChArUco/AprilGrid accuracy figures (docs/boards.md: 40 moments,
// the board partly outside some views), against MC-Calib's time on this machine.
// MC-Calib cannot be built here (no Debian package), so its figures are the ones
// measured on this machine and recorded with the requirement: 20-22 s wall for the
// ChArUco set, 15-17 s of it board detection, with 2 threads.
//
// The set is rendered once (`hoikit simulate board-rig --cameras 4 --width 1280
// --height 720 --views 40 --board SPEC`, seed 1) into a temporary folder, or taken from
// `--dir` (a folder that command wrote; then give its `--board`). Each repeat runs the
// calibrate stage on the four folders as the CLI does (calibrate_images_stage.h:
// decoding, detection, intrinsics per camera, the shared-board rig, the rig file) and
// records the wall and process CPU time of the detection (decoding included) and of
// the rest (the optimisation: intrinsics, rig, writing), and the 1-minute load average
// before the run. Prints JSON: per board the medians, the run with the lowest load,
// the ratio of the median wall time to MC-Calib's 20 and 22 s, and the accuracy of the
// last run against the truth (worst fx/fy relative error, cx/cy px, relative rotation
// degrees and translation mm, as `hoikit compare --rig --truth` gives them).
//
//   hoikit_board_calibrate_ratio_bench [--board SPEC]... [--dir DIR] [--repeat N]
//                                      [--threads N] [--keep]
//
// Default: both boards below, 3 repeats, 2 threads (MC-Calib's figures are with 2).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <vector>

#include "bench_main.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/pipeline/calibrate_images_stage.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/simulate_board_rig_stage.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

constexpr const char* kDefaultBoards[] = {"charuco:9x7:0.06:0.045:DICT_6X6_1000",
                                          "aprilgrid:6x5:0.07:0.3"};
constexpr int kCameras = 4;
constexpr double kMcCalibWallS[2] = {20.0, 22.0};    // the ChArUco set, 2 threads
constexpr double kMcCalibDetectS[2] = {15.0, 17.0};  // of it, board detection

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double LoadAverage() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

struct Run {
  double load = 0.0;
  double detect_wall_s = 0.0, detect_cpu_s = 0.0;
  double total_wall_s = 0.0, total_cpu_s = 0.0;
  double OptimiseWall() const { return total_wall_s - detect_wall_s; }
  double OptimiseCpu() const { return total_cpu_s - detect_cpu_s; }
};

void Render(const fs::path& dir, const CalibrationBoard& board) {
  BoardRigSessionOptions options;
  options.world.cameras = kCameras;
  options.world.moments = 40;
  options.world.lens.width = 1280;
  options.world.lens.height = 720;
  options.world.target = board;
  options.source = "hoikit_board_calibrate_ratio_bench";
  const auto start = std::chrono::steady_clock::now();
  WriteBoardRigSession(dir, options);
  std::fprintf(stderr, "rendered %s in %.1f s\n", dir.c_str(), SecondsSince(start));
}

nlohmann::json Accuracy(const fs::path& dir, const fs::path& out) {
  const CompareSummary compare = CompareRigFiles(out, dir / "ground_truth" / "rig.yaml");
  double f = 0, c = 0, rot = 0, trans = 0;
  for (const CameraComparison& cam : compare.cameras) {
    f = std::max({f, cam.intrinsics.fx_rel_err, cam.intrinsics.fy_rel_err});
    c = std::max({c, cam.intrinsics.cx_err_px, cam.intrinsics.cy_err_px});
    rot = std::max(rot, cam.pose.rot_err_deg);
    trans = std::max(trans, cam.pose.trans_err_mm);
  }
  return {{"worst_f_rel", f}, {"worst_c_px", c}, {"worst_rot_deg", rot},
          {"worst_trans_mm", trans}};
}

nlohmann::json Bench(const std::string& spec, const fs::path& dir, int repeat) {
  const CalibrationBoard board = CalibrationBoard::Parse(spec);
  std::vector<CameraFolder> folders;
  for (int c = 0; c < kCameras; ++c) {
    const std::string name = "cam" + std::to_string(c);
    folders.emplace_back(name, dir / "images" / name);
  }
  const fs::path out = dir / "results" / "rig.yaml";
  fs::create_directories(out.parent_path());
  std::vector<Run> runs;
  CalibrateImagesSummary summary;
  for (int r = 0; r < repeat; ++r) {
    Run run;
    run.load = LoadAverage();
    const auto start = std::chrono::steady_clock::now();
    const double start_cpu = ProcessCpuSeconds();
    summary = CalibrateImageFolders(folders, board, out, {});
    run.total_wall_s = SecondsSince(start);
    run.total_cpu_s = ProcessCpuSeconds() - start_cpu;
    run.detect_wall_s = summary.calibration.cameras.at(0).detect_s;
    run.detect_cpu_s = summary.calibration.detect_cpu_s;
    runs.push_back(run);
    std::fprintf(stderr, "%s run %d: load %.1f, wall %.2f s (detect %.2f), cpu %.2f s (detect %.2f)\n",
                 spec.c_str(), r, run.load, run.total_wall_s, run.detect_wall_s,
                 run.total_cpu_s, run.detect_cpu_s);
  }
  auto median_of = [&](auto get) {
    std::vector<double> v;
    for (const Run& run : runs) v.push_back(get(run));
    return Median(v);
  };
  const Run& quiet = *std::min_element(
      runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.load < b.load; });
  nlohmann::json j;
  j["board"] = spec;
  j["dir"] = dir.string();
  j["complete"] = summary.Complete();
  j["median"] = {{"detect_wall_s", median_of([](const Run& r) { return r.detect_wall_s; })},
                 {"detect_cpu_s", median_of([](const Run& r) { return r.detect_cpu_s; })},
                 {"optimise_wall_s", median_of([](const Run& r) { return r.OptimiseWall(); })},
                 {"optimise_cpu_s", median_of([](const Run& r) { return r.OptimiseCpu(); })},
                 {"total_wall_s", median_of([](const Run& r) { return r.total_wall_s; })},
                 {"total_cpu_s", median_of([](const Run& r) { return r.total_cpu_s; })}};
  j["lowest_load_run"] = {{"load", quiet.load},
                          {"detect_wall_s", quiet.detect_wall_s},
                          {"optimise_wall_s", quiet.OptimiseWall()},
                          {"total_wall_s", quiet.total_wall_s},
                          {"total_cpu_s", quiet.total_cpu_s}};
  const double wall = j["median"]["total_wall_s"];
  const double detect = j["median"]["detect_wall_s"];
  j["ratio_to_mccalib_wall"] = {wall / kMcCalibWallS[1], wall / kMcCalibWallS[0]};
  j["ratio_to_mccalib_detect"] = {detect / kMcCalibDetectS[1], detect / kMcCalibDetectS[0]};
  j["ratio_lowest_load_run"] = {quiet.total_wall_s / kMcCalibWallS[1],
                                quiet.total_wall_s / kMcCalibWallS[0]};
  j["accuracy"] = Accuracy(dir, out);
  return j;
}

int Main(int argc, char** argv) {
  std::vector<std::string> boards;
  fs::path dir;
  int repeat = 3, threads = 2;
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--keep")) {
      keep = true;
    } else if (has_value && !std::strcmp(argv[i], "--board")) {
      boards.push_back(argv[++i]);
    } else if (has_value && !std::strcmp(argv[i], "--dir")) {
      dir = argv[++i];
    } else if (has_value && !std::strcmp(argv[i], "--repeat")) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (has_value && !std::strcmp(argv[i], "--threads")) {
      threads = std::max(0, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "unknown or incomplete option %s (see the file's comment)\n",
                   argv[i]);
      return 2;
    }
  }
  if (!dir.empty() && boards.size() != 1) {
    std::fprintf(stderr, "--dir needs the one --board its images show\n");
    return 2;
  }
  if (boards.empty()) boards.assign(std::begin(kDefaultBoards), std::end(kDefaultBoards));
  SetNumThreads(threads);
  nlohmann::json out;
  out["threads"] = threads;
  out["repeat"] = repeat;
  out["mccalib_charuco_wall_s"] = {kMcCalibWallS[0], kMcCalibWallS[1]};
  out["mccalib_charuco_detect_s"] = {kMcCalibDetectS[0], kMcCalibDetectS[1]};
  for (const std::string& spec : boards) {
    fs::path set = dir;
    if (set.empty()) {
      set = fs::temp_directory_path() /
            ("hoikit_board_bench_" + std::to_string(::getpid()) + "_" +
             spec.substr(0, spec.find(':')));
      Render(set, CalibrationBoard::Parse(spec));
    }
    out["boards"].push_back(Bench(spec, set, repeat));
    if (dir.empty() && !keep) fs::remove_all(set);
  }
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

}  // namespace
}  // namespace hoikit

int main(int argc, char** argv) {
  return hoikit::RunBenchmarkProgram(hoikit::Main, argc, argv);
}
