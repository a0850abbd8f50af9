// hoikit range --camera CAM.yaml --keypoints FILE.jsonl: keypoints in, one JSON line per
// frame out (distance, palm position, model, touch state and events, cursor), flushed
// per line so it can drive an interface in real time. Malformed input lines are
// reported on stderr with their line number and skipped.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "commands.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/one_euro.h"
#include "hoikit/ranging/touch.h"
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
  f.touch.Check();
  const Camera camera = ReadIntrinsicsYaml(f.camera).camera;
  RangingCalibrationFile cal;
  if (!f.calibration.empty()) cal = ReadRangingCalibration(f.calibration);
  int paper = 0;
  if (f.model == "model1" || f.model == "model2" || f.model == "model3" ||
      f.model == "model4") {
    paper = f.model[5] - '0';
  } else if (f.model != "hoikit") {
    ThrowUsage("--model must be hoikit, model1, model2, model3 or model4");
  }
  PaperRangingParams params;
  params.population = AveragePalmTriangle();
  if (cal.paper) params = *cal.paper;
  if (!f.device.empty()) params.angles = CameraAnglesFromDevice(ParseDevice(f.device));
  if (paper >= 2 && !params.snn) {
    ThrowUsage(f.model +
               " needs the SNN: hoikit range calibrate --fit-keypoints ... "
               "--fit-truth ... --out CAL.json, then --calibration CAL.json");
  }
  if (paper == 4 && !cal.subject)
    ThrowUsage("model4 needs a subject: --calibration CAL.json");
  if (cal.subject) params.subject = cal.subject;

  std::ifstream file;
  std::istream* in = &std::cin;
  if (f.keypoints != "-") {
    file.open(f.keypoints);
    if (!file) ThrowIo("cannot read", {f.keypoints});
    in = &file;
  }
  KeypointLineReader reader(*in, f.keypoints == "-" ? "stdin" : f.keypoints);
  OneEuroFilter filter(f.filter);
  TouchTracker touch(f.touch);
  const PalmCalibration* subject = cal.subject ? &*cal.subject : nullptr;
  std::optional<Eigen::Vector3d> prior_normal;
  int frames = 0, ranged = 0, skipped = 0;
  while (true) {
    std::optional<KeypointFrame> frame;
    try {
      frame = reader.Next();
    } catch (const Error& e) {
      std::fprintf(stderr, "hoikit range: %s; line skipped\n", e.what());
      ++skipped;
      continue;
    }
    if (!frame) break;
    ++frames;
    nlohmann::json out = {{"frame", frame->frame}, {"t", frame->t}, {"model", f.model}};
    std::optional<double> distance;
    const HandDetection* hand = nullptr;
    for (const HandDetection& h : frame->hands) {
      if (hand == nullptr || h.score > hand->score) hand = &h;
    }
    if (hand == nullptr) {
      out["distance"] = nullptr;
      out["reason"] = "no_hand";
    } else {
      ObservationOptions observation;
      observation.fingers = false;  // the models use the palm, the cursor the index tip
      const PalmObservation obs = ObservePalm(*hand, camera, observation);
      RangeStatus status;
      double raw = 0.0;
      Eigen::Vector3d palm = Eigen::Vector3d::Zero();
      if (paper == 0) {
        const HoikitRange r =
            RangeHoikit(obs, subject, {}, prior_normal ? &*prior_normal : nullptr);
        status = r.status;
        raw = r.distance;
        palm = r.palm_in_cam;
        if (status == RangeStatus::kOk) {
          prior_normal = r.palm_normal;
          out["used_keypoints"] = r.used;
          out["layout"] = std::string(LayoutSourceName(r.layout));
        }
      } else {
        const PaperRange r = RangePaperModel(static_cast<PaperModel>(paper), obs, params);
        status = r.status;
        raw = r.distance;
        const Eigen::Vector2d n(r.image_offset.x() / obs.focal_xy.x(),
                                r.image_offset.y() / obs.focal_xy.y());
        palm = raw * Eigen::Vector3d(n.x(), n.y(), 1.0).normalized();
        if (r.snn_refused) out["snn"] = "refused: outside its calibrated range";
      }
      if (status == RangeStatus::kOk) {
        const double d = f.no_filter ? raw : filter.Filter(raw, frame->t);
        distance = d;
        ++ranged;
        out["distance"] = d;
        out["distance_raw"] = raw;
        out["palm_in_cam"] = {palm.x() * d / raw, palm.y() * d / raw, palm.z() * d / raw};
        out["filter_lag_s"] = f.no_filter ? 0.0 : filter.lag();
      } else {
        out["distance"] = nullptr;
        out["reason"] = std::string(RangeStatusName(status));
        out["message"] = std::string(RangeStatusMessage(status));
      }
      const int cursor_kp = obs.usable[kIndexTip] ? kIndexTip : kMiddleMcp;
      if (obs.usable[cursor_kp]) {
        const Eigen::Vector2d c = CursorFromPixel(hand->keypoints[cursor_kp].pixel,
                                                  camera.width, camera.height);
        out["cursor"] = {c.x(), c.y()};
      }
    }
    nlohmann::json events = nlohmann::json::array();
    for (TouchEvent e : touch.Update(distance))
      events.push_back(std::string(TouchEventName(e)));
    out["state"] = std::string(TouchStateName(touch.state()));
    out["events"] = events;
    std::fputs((out.dump() + "\n").c_str(), stdout);
    std::fflush(stdout);
  }
  std::fprintf(stderr, "hoikit range: %d frames, %d with a distance, %d lines skipped\n",
               frames, ranged, skipped);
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
                   "hoikit (default), model1, model2, model3, model4");
  group.add_option("--device", f->device,
                   "Device orientation yaw,pitch,roll in degrees (intrinsic z-y-x)");
  group.add_option("--hover", f->touch.hover_distance, "Hover below this distance (m)");
  group.add_option("--press", f->touch.press_distance, "Press below this distance (m)");
  group.add_option("--release", f->touch.release_distance,
                   "Release above this distance (m, > --press: hysteresis)");
  group.add_option("--min-cutoff", f->filter.min_cutoff, "One-Euro cutoff at rest (Hz)");
  group.add_option("--beta", f->filter.beta, "One-Euro speed coefficient");
  group.add_flag("--no-filter", f->no_filter, "Raw per-frame distances");
  *action = [f] { return Stream(*f); };
}

}  // namespace hoikit::cli
