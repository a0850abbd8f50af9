// Calibrate and locate on the default synthetic session (hoikit simulate box --seed 1).
// The session is rendered afresh into a temporary folder of this
// process (a session left by an older build would measure an older world), or taken
// from HOIKIT_BENCH_SESSION when that names an existing session (to reuse one). Each
// stage runs once per benchmark (they take seconds). Counters give the largest
// ground-truth errors over the cameras, so a speed-up that costs accuracy shows.
//
//   build/bench/hoikit_calib_bench [--benchmark_filter=Locate]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "hoikit/pipeline/calibrate_stage.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/locate_stage.h"
#include "hoikit/pipeline/simulate_box_stage.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

const fs::path& Session() {
  static const fs::path session = [] {
    const char* env = std::getenv("HOIKIT_BENCH_SESSION");
    if (env != nullptr && fs::exists(fs::path(env) / "session.yaml"))
      return fs::path(env);
    const fs::path dir = fs::temp_directory_path() /
                         ("hoikit_calib_bench_session_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    BoxSessionOptions options;
    options.source = "hoikit_calib_bench (hoikit simulate box --seed 1)";
    WriteBoxSession(dir, options);
    std::atexit([] { fs::remove_all(fs::temp_directory_path() /
                                    ("hoikit_calib_bench_session_" +
                                     std::to_string(::getpid()))); });
    return dir;
  }();
  return session;
}

void AddErrorCounters(benchmark::State& state) {
  const CompareSummary compare = CompareSession(Session());
  double fx = 0, cxy = 0, dist = 0, rot = 0, trans = 0, ratio = 0;
  for (const CameraComparison& c : compare.cameras) {
    fx = std::max({fx, c.intrinsics.fx_rel_err, c.intrinsics.fy_rel_err});
    cxy = std::max({cxy, c.intrinsics.cx_err_px, c.intrinsics.cy_err_px});
    dist = std::max(dist, c.intrinsics.dist_max_px);
    rot = std::max(rot, c.pose.rot_err_deg);
    trans = std::max(trans, c.pose.trans_err_mm);
    if (c.calib_detect_rms_px > 0)
      ratio = std::max(ratio, c.calib_rms_px / c.calib_detect_rms_px);
  }
  state.counters["f_rel_err_max"] = fx;
  state.counters["cxy_err_px_max"] = cxy;
  state.counters["dist_px_max"] = dist;
  state.counters["rot_err_deg_max"] = rot;
  state.counters["trans_err_mm_max"] = trans;
  state.counters["rms_over_detect_rms_max"] = ratio;
}

void BM_CalibrateSession(benchmark::State& state) {
  Session();
  for (auto _ : state) {
    const CalibrateSummary summary = CalibrateSession(Session(), {});
    if (summary.NumFailed() > 0) state.SkipWithError("a camera failed to calibrate");
  }
}
BENCHMARK(BM_CalibrateSession)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_LocateSession(benchmark::State& state) {
  Session();
  for (auto _ : state) {
    const LocateSummary summary = LocateSession(Session(), {});
    if (summary.NumFailed() > 0) state.SkipWithError("a camera failed to locate");
  }
  AddErrorCounters(state);
}
BENCHMARK(BM_LocateSession)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
