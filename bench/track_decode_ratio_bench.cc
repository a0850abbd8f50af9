// `hoikit track` against the single-threaded decoding of the same session's capture
// images, timed in one process so the machine's load is the same for both: the time
// users wait for the command as a multiple of the least any tracker of these files
// must spend (reading them once). Runs, alternating, the decoding of every capture
// image (capture/step_NNN/<camera>.png, the rig's cameras) in a plain loop on one
// thread through hoikit's image reader, then the track stage (all cores), each
// `--repeat` times; prints the medians, their ratio, the process's CPU times and the
// load average, and the track's errors against the session's ground truth, as JSON.
//
// The session: SESSION when given, else the default box session (hoikit simulate box
// --seed 1) rendered into a temporary folder (minutes). The rig: SESSION/results/rig.yaml
// when present (after calibrate and locate), else --rig, else ground_truth/rig.yaml.
//
// The first decoding runs before any track run; the later ones after the track stage
// has raised glibc's thresholds (pipeline/image_heap.h), which speeds the decoding a
// little (the ratio is then, if anything, pessimistic).
//
//   hoikit_track_decode_ratio_bench [SESSION] [--rig RIG.yaml] [--repeat N]
//                                   [--max-search-width PX]  (0: full-size search)
//                                   [--whole-image-search]  (no region search)
#include <sys/resource.h>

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
#include "hoikit/io/base/image_file.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/simulate_box_stage.h"
#include "hoikit/pipeline/track_compare.h"
#include "hoikit/pipeline/track_stage.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Seconds to decode every capture image of `session` one after another; *images gets
// the number decoded (a check that the loop did the work).
double DecodeAll(const fs::path& session, int* images) {
  const SessionLayout layout(session);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  const double start = Now();
  *images = 0;
  for (int step = 0; step < spec.num_steps; ++step) {
    for (const std::string& camera : spec.cameras) {
      const cv::Mat gray = ReadImage(layout.CaptureImage(step, camera), ImageColour::kGray);
      *images += !gray.empty();
    }
  }
  return Now() - start;
}

nlohmann::json Errors(const BodyTrackComparison& c) {
  return {{"steps_tracked", c.steps_tracked},
          {"rot_err_deg_max", c.rot_err_deg_max},
          {"trans_err_mm_max", c.trans_err_mm_max},
          {"rot_err_deg_max_multiview", c.rot_err_deg_max_multiview},
          {"trans_err_mm_max_multiview", c.trans_err_mm_max_multiview},
          {"rot_err_deg_rms", c.rot_err_deg_rms},
          {"trans_err_mm_rms", c.trans_err_mm_rms}};
}

int Run(int argc, char** argv) {
  fs::path session, rig;
  int repeat = 3;
  TrackStageOptions options;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--whole-image-search")) {
      options.region_search.enabled = false;
    } else if (!std::strcmp(argv[i], "--max-search-width") && i + 1 < argc) {
      options.aruco.max_search_width = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--rig") && i + 1 < argc) {
      rig = argv[++i];
    } else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else {
      session = argv[i];
    }
  }
  fs::path temporary;
  if (session.empty()) {
    temporary = fs::temp_directory_path() /
                ("hoikit_track_ratio_session_" + std::to_string(::getpid()));
    BoxSessionOptions options;
    options.source = "hoikit_track_decode_ratio_bench (hoikit simulate box --seed 1)";
    std::fprintf(stderr, "rendering the default session into %s ...\n",
                 temporary.c_str());
    WriteBoxSession(temporary, options);
    session = temporary;
  }
  const SessionLayout layout(session);
  if (!fs::exists(layout.Results().Rig())) {
    options.rig = rig.empty() ? session / "ground_truth" / "rig.yaml" : rig;
  } else if (!rig.empty()) {
    options.rig = rig;
  }
  std::vector<double> decode_s, track_s, detect_s;
  int images = 0;
  TrackStageSummary summary;
  for (int r = 0; r < repeat; ++r) {
    decode_s.push_back(DecodeAll(session, &images));
    const double start = Now();
    summary = TrackSession(session, options);
    track_s.push_back(Now() - start);
    detect_s.push_back(summary.detect_s);
  }
  const TrackComparison compare = CompareTracking(session);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  nlohmann::json out;
  out["session"] = session.string();
  out["rig"] = options.rig.empty() ? layout.Results().Rig().string() : options.rig.string();
  out["images"] = images;
  out["repeat"] = repeat;
  out["max_search_width"] = options.aruco.max_search_width;
  out["region_search"] = options.region_search.enabled;
  out["whole_image_searches"] = summary.whole_image_searches;
  out["decode_single_thread_s"] = decode_s;
  out["track_s"] = track_s;
  out["track_detect_s"] = detect_s;
  out["decode_single_thread_s_median"] = Median(decode_s);
  out["track_s_median"] = Median(track_s);
  out["ratio_track_to_decode"] = Median(track_s) / Median(decode_s);
  out["process_cpu_s"] = {
      {"user", usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec},
      {"system", usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec}};
  out["load_average_1_5_15"] = {load[0], load[1], load[2]};
  out["object"] = Errors(compare.object);
  for (const auto& [name, c] : compare.fingertips) out["fingertips"][name] = Errors(c);
  std::printf("%s\n", out.dump(2).c_str());
  if (!temporary.empty()) fs::remove_all(temporary);
  return 0;
}

}  // namespace
}  // namespace hoikit

int main(int argc, char** argv) {
  return hoikit::RunBenchmarkProgram(hoikit::Run, argc, argv);
}
