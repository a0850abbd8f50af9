#include "hoikit/pipeline/range_stream_stage.h"

#include <fmt/format.h>

#include "hoikit/core/check.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/ranging/triangle_ranging.h"

namespace hoikit {

std::string RangeStreamOptions::ModelName() const {
  return paper_model == 0 ? "hoikit" : "model" + std::to_string(paper_model);
}

void RangeStreamOptions::Check() const {
  HOIKIT_CHECK_OPTION(RangeStreamOptions, paper_model,
                      paper_model >= 0 && paper_model <= 4);
  touch.Check();
  filter.Check();
}

std::string RangeStreamSummary::BriefReport() const {
  return fmt::format("Range stream: {} frames, {} with a distance, {} lines skipped.",
                     frames, ranged, skipped);
}

RangeStreamSummary RangeKeypointStream(const std::filesystem::path& camera_yaml,
                                       const std::string& keypoints,
                                       const std::filesystem::path& calibration,
                                       const RangeStreamOptions& options,
                                       const RangeStreamCallbacks& callbacks) {
  options.Check();
  const Camera camera = ReadIntrinsicsYaml(camera_yaml).camera;
  RangingCalibrationFile cal;
  if (!calibration.empty()) cal = ReadRangingCalibration(calibration);
  const int paper = options.paper_model;
  const std::string model = options.ModelName();
  PaperRangingParams params;
  params.population = AveragePalmTriangle();
  if (cal.paper) params = *cal.paper;
  if (options.device) params.angles = CameraAnglesFromDevice(*options.device);
  if (paper >= 2 && !params.snn) {
    ThrowUsage(model +
               " needs the SNN: hoikit range calibrate --fit-keypoints ... "
               "--fit-truth ... --out CAL.json, then --calibration CAL.json");
  }
  if (paper == 4 && !cal.subject)
    ThrowUsage("model4 needs a subject: --calibration CAL.json");
  if (cal.subject) params.subject = cal.subject;

  KeypointStream reader(keypoints);
  OneEuroFilter filter(options.filter);
  TouchTracker touch(options.touch);
  const PalmCalibration* subject = cal.subject ? &*cal.subject : nullptr;
  std::optional<Eigen::Vector3d> prior_normal;
  RangeStreamSummary summary;
  while (true) {
    std::optional<KeypointFrame> frame;
    try {
      frame = reader.Next();
    } catch (const Error& e) {
      if (callbacks.on_skipped_line) callbacks.on_skipped_line(e);
      ++summary.skipped;
      continue;
    }
    if (!frame) break;
    ++summary.frames;
    RangedFrame out;
    out.frame = frame->frame;
    out.t = frame->t;
    std::optional<double> distance;
    const HandDetection* hand = nullptr;
    for (const HandDetection& h : frame->hands) {
      if (hand == nullptr || h.score > hand->score) hand = &h;
    }
    if (hand != nullptr) {
      out.has_hand = true;
      ObservationOptions observation;
      observation.fingers = false;  // the models use the palm, the cursor the index tip
      const PalmObservation obs = ObservePalm(*hand, camera, observation);
      double raw = 0.0;
      Eigen::Vector3d palm = Eigen::Vector3d::Zero();
      if (paper == 0) {
        const HoikitRange r =
            RangeHoikit(obs, subject, {}, prior_normal ? &*prior_normal : nullptr);
        out.status = r.status;
        raw = r.distance;
        palm = r.palm_in_cam;
        if (r.status == RangeStatus::kOk) {
          prior_normal = r.palm_normal;
          out.used_keypoints = r.used;
          out.keypoint_weights = r.weight;
          out.layout = r.layout;
        }
      } else {
        const PaperRange r = RangePaperModel(static_cast<PaperModel>(paper), obs, params);
        out.status = r.status;
        raw = r.distance;
        const Eigen::Vector2d n(r.image_offset.x() / obs.focal_xy.x(),
                                r.image_offset.y() / obs.focal_xy.y());
        palm = raw * Eigen::Vector3d(n.x(), n.y(), 1.0).normalized();
        out.snn_refused = r.snn_refused;
      }
      if (out.status == RangeStatus::kOk) {
        const double d = options.filter_distances ? filter.Filter(raw, frame->t) : raw;
        distance = d;
        ++summary.ranged;
        out.distance = d;
        out.distance_raw = raw;
        out.palm_in_cam = {palm.x() * d / raw, palm.y() * d / raw, palm.z() * d / raw};
        out.filter_lag_s = options.filter_distances ? filter.lag() : 0.0;
      }
      const int cursor_kp = obs.usable[kIndexTip] ? kIndexTip : kMiddleMcp;
      if (obs.usable[cursor_kp]) {
        out.cursor = CursorFromPixel(hand->keypoints[cursor_kp].pixel, camera.width,
                                     camera.height);
      }
    }
    out.events = touch.Update(distance);
    out.state = touch.state();
    if (callbacks.on_frame) callbacks.on_frame(out);
  }
  return summary;
}

}  // namespace hoikit
