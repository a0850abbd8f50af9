#include "hoikit/pipeline/frame_ranger.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/hand/skeleton.h"
#include "hoikit/ranging/observation.h"
#include "hoikit/ranging/ranging_bound.h"
#include "hoikit/ranging/triangle_ranging.h"

namespace hoikit {
namespace {

// See the header: the Cramér–Rao 1σ at the fitted distance, from the 2D keypoints alone
// (the stream has no truth of the world landmarks' noise).
std::optional<double> DistanceSigma(const PalmObservation& obs, const HoikitRange& r,
                                    const Camera& camera) {
  PalmBoundFrame frame;
  const double z = r.palm_in_cam.z();
  int n = 0;
  for (int i = 0; i < static_cast<int>(kPalmKeypoints.size()); ++i) {
    const int k = kPalmKeypoints[i];
    frame.palm_in_cam[i] =
        z * Eigen::Vector3d(obs.normalised[k].x(), obs.normalised[k].y(), 1.0);
    n += obs.usable[k];
  }
  if (n < 3 || !(z > 0)) return std::nullopt;
  const double dof_scale = std::sqrt(2.0 * n / std::max(2.0 * n - 6.0, 1.0));
  const double sigma_px = std::max(kMinKeypointSigmaPx, r.rms_px * dof_scale);
  for (int i = 0; i < static_cast<int>(kPalmKeypoints.size()); ++i) {
    frame.noise_px[i] = obs.usable[kPalmKeypoints[i]] ? sigma_px : 0.0;
  }
  return DistanceCrbStd(frame, camera, {.with_world_landmarks = false});
}

}  // namespace

FrameRanger::FrameRanger(const Camera& camera, const RangingCalibrationFile& calibration,
                         const RangeStreamOptions& options)
    : camera_(camera),
      calibration_(calibration),
      options_(options),
      filter_(options.filter),
      touch_(options.touch) {
  options_.Check();
  const int paper = options_.paper_model;
  const std::string model = options_.ModelName();
  params_.population = AveragePalmTriangle();
  if (calibration_.paper) params_ = *calibration_.paper;
  if (options_.device) params_.angles = CameraAnglesFromDevice(*options_.device);
  if (paper >= 2 && !params_.snn) {
    ThrowUsage(model +
               " needs the SNN: hoikit range calibrate --fit-keypoints ... "
               "--fit-truth ... --out CAL.json, then --calibration CAL.json");
  }
  if (paper == 4 && !calibration_.subject)
    ThrowUsage("model4 needs a subject: --calibration CAL.json");
  if (calibration_.subject) params_.subject = calibration_.subject;
}

RangedFrame FrameRanger::Range(const KeypointFrame& frame) {
  const int paper = options_.paper_model;
  const PalmCalibration* subject = calibration_.subject ? &*calibration_.subject : nullptr;
  RangedFrame out;
  out.frame = frame.frame;
  out.t = frame.t;
  std::optional<double> distance;
  const HandDetection* hand = nullptr;
  for (const HandDetection& h : frame.hands) {
    if (hand == nullptr || h.score > hand->score) hand = &h;
  }
  if (hand != nullptr) {
    out.has_hand = true;
    ObservationOptions observation;
    observation.fingers = false;  // the models use the palm, the cursor the index tip
    const PalmObservation obs = ObservePalm(*hand, camera_, observation);
    double raw = 0.0;
    Eigen::Vector3d palm = Eigen::Vector3d::Zero();
    std::optional<double> sigma;
    if (paper == 0) {
      const HoikitRange r =
          RangeHoikit(obs, subject, {}, prior_normal_ ? &*prior_normal_ : nullptr);
      out.status = r.status;
      raw = r.distance;
      palm = r.palm_in_cam;
      if (r.status == RangeStatus::kOk) {
        prior_normal_ = r.palm_normal;
        out.used_keypoints = r.used;
        out.keypoint_weights = r.weight;
        out.layout = r.layout;
        sigma = DistanceSigma(obs, r, camera_);
      }
    } else {
      const PaperRange r = RangePaperModel(static_cast<PaperModel>(paper), obs, params_);
      out.status = r.status;
      raw = r.distance;
      const Eigen::Vector2d n(r.image_offset.x() / obs.focal_xy.x(),
                              r.image_offset.y() / obs.focal_xy.y());
      palm = raw * Eigen::Vector3d(n.x(), n.y(), 1.0).normalized();
      out.snn_refused = r.snn_refused;
    }
    if (out.status == RangeStatus::kOk) {
      const double d = options_.filter_distances ? filter_.Filter(raw, frame.t) : raw;
      distance = d;
      out.distance = d;
      out.distance_raw = raw;
      out.palm_in_cam = palm * (d / raw);
      out.filter_lag_s = options_.filter_distances ? filter_.lag() : 0.0;
      out.distance_sigma = sigma;
    }
    const int cursor_kp = obs.usable[kIndexTip] ? kIndexTip : kMiddleMcp;
    if (obs.usable[cursor_kp]) {
      out.cursor = CursorFromPixel(hand->keypoints[cursor_kp].pixel, camera_.width,
                                   camera_.height);
    }
  }
  out.events = touch_.Update(distance);
  out.state = touch_.state();
  return out;
}

}  // namespace hoikit
