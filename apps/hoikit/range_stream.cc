// hoikit range --camera CAM.yaml --keypoints FILE.jsonl: keypoints in, one JSON line per
// frame out (distance, palm position, model, touch state and events, cursor), flushed
// per line so it can drive an interface in real time. Malformed input lines are
// reported on stderr with their line number and skipped
// (pipeline/range_stream_stage.h).
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/range_stream_stage.h"
#include "hoikit/report/range_report.h"
#include "range_common.h"

namespace hoikit::cli {

EulerIntrinsicZYX ParseDevice(const std::string& text) {
  if (text.empty()) return {};
  std::istringstream in(text);
  double v[3];
  char c1 = 0, c2 = 0;
  if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' ||
      !std::isfinite(v[0] + v[1] + v[2])) {
    ThrowUsage("--device must be yaw,pitch,roll in degrees, e.g. 0,4,12");
  }
  constexpr double k = std::numbers::pi / 180.0;
  return {k * v[0], k * v[1], k * v[2]};
}

namespace {

struct StreamFlags {
  std::string camera, keypoints, calibration, model = "hoikit", device;
  TouchOptions touch;
  OneEuroOptions filter;
  bool no_filter = false;
};

int Stream(const StreamFlags& f) {
  if (f.camera.empty() || f.keypoints.empty()) {
    ThrowUsage(
        "streaming needs --camera CAM.yaml and --keypoints FILE.jsonl (- for stdin)",
        "or use a subcommand: hoikit range calibrate | eval");
  }
  RangeStreamOptions options;
  if (f.model == "model1" || f.model == "model2" || f.model == "model3" ||
      f.model == "model4") {
    options.paper_model = f.model[5] - '0';
  } else if (f.model != "hoikit") {
    ThrowUsage("--model must be hoikit, model1, model2, model3 or model4");
  }
  if (!f.device.empty()) options.device = ParseDevice(f.device);
  options.touch = f.touch;
  options.filter = f.filter;
  options.filter_distances = !f.no_filter;
  RangeStreamCallbacks callbacks;
  callbacks.on_frame = [&](const RangedFrame& frame) {
    std::fputs((RangedFrameJson(frame, options.ModelName()).dump() + "\n").c_str(),
               stdout);
    std::fflush(stdout);
  };
  callbacks.on_skipped_line = [](const Error& e) { PrintRangeSkippedLine(e, stderr); };
  const RangeStreamSummary summary =
      RangeKeypointStream(f.camera, f.keypoints, f.calibration, options, callbacks);
  PrintRangeStream(summary, stderr);
  return 0;
}

}  // namespace

void AddRangeStream(CLI::App& group, SubcommandAction* action) {
  auto f = std::make_shared<StreamFlags>();
  group.add_option("--camera", f->camera, "Intrinsics YAML (streaming)");
  group.add_option("--keypoints", f->keypoints, "Keypoint JSON lines, - for stdin");
  group.add_option("--calibration", f->calibration,
                   "Calibration JSON from hoikit range calibrate");
  group.add_option("--model", f->model,
                   "hoikit (ours) or model1..model4 (the floating-touch paper's models, "
                   "docs/ranging.md)")
      ->check(CLI::IsMember({"hoikit", "model1", "model2", "model3", "model4"}))
      ->capture_default_str();
  group.add_option("--device", f->device,
                   "Device orientation yaw,pitch,roll in degrees (intrinsic z-y-x)");
  group.add_option("--hover", f->touch.hover_distance, "Hover below this distance, metres")
      ->check(Above(0))
      ->capture_default_str();
  group.add_option("--press", f->touch.press_distance, "Press below this distance, metres")
      ->check(Above(0))
      ->capture_default_str();
  group.add_option("--release", f->touch.release_distance,
                   "Release above this distance, metres (> --press: hysteresis)")
      ->check(Above(0))
      ->capture_default_str();
  group.add_option("--min-cutoff", f->filter.min_cutoff,
                   "One-Euro filter cutoff at rest, Hz")
      ->check(Above(0))
      ->capture_default_str();
  group.add_option("--beta", f->filter.beta,
                   "One-Euro filter speed coefficient: cutoff increase in Hz per m/s of speed (1/m)")
      ->check(AtLeast(0))
      ->capture_default_str();
  group.add_flag("--no-filter", f->no_filter, "Raw per-frame distances");
  *action = [f] { return Stream(*f); };
}

}  // namespace hoikit::cli
