#include "hoikit/ranging/palm_pnp_ranging.h"

#include <algorithm>

#include "hoikit/hand/hand_model.h"
#include "hoikit/ranging/detector_bias.h"

namespace hoikit {

std::string_view LayoutSourceName(LayoutSource source) {
  switch (source) {
    case LayoutSource::kSubject:
      return "subject";
    case LayoutSource::kWorldLandmarks:
      return "world_landmarks";
    case LayoutSource::kAverageHand:
      return "average_hand";
  }
  return "average_hand";
}

std::array<Eigen::Vector3d, 5> AveragePalmLayout(HandSide side) {
  const auto p = HandKeypointsInHand(AverageHandShape(), HandArticulation{}, side);
  std::array<Eigen::Vector3d, 5> layout;
  for (int j = 0; j < 5; ++j) layout[j] = p[kPalmKeypoints[j]];
  return layout;
}

HoikitRange RangeHoikit(const PalmObservation& obs, const PalmCalibration* subject,
                        const PalmPoseOptions& options,
                        const Eigen::Vector3d* prior_normal) {
  HoikitRange r;
  std::array<Eigen::Vector3d, 5> layout;
  if (subject != nullptr) {
    layout = subject->layout;
    if (subject->side != obs.side) {
      for (auto& x : layout) x.x() = -x.x();
    }
    r.layout = LayoutSource::kSubject;
  } else if (obs.world) {
    Eigen::Vector3d wc = Eigen::Vector3d::Zero();
    for (int i : kPalmKeypoints) wc += (*obs.world)[i] / 5.0;
    for (int j = 0; j < 5; ++j) layout[j] = (*obs.world)[kPalmKeypoints[j]] - wc;
    r.layout = LayoutSource::kWorldLandmarks;
  } else {
    layout = AveragePalmLayout(obs.side);
    r.layout = LayoutSource::kAverageHand;
  }
  PalmPose pose;
  if (subject != nullptr && subject->detector_contraction_px != 0.0) {
    // The layout was measured with the detector's contraction removed; so must be the
    // frame (detector_bias.h).
    PalmObservation debiased = obs;
    RemoveDetectorBias(subject->detector_contraction_px, &debiased);
    pose = SolvePalmPose(debiased, layout, options, prior_normal);
    // A palm keypoint missing, muted or rejected: the usable ones' centroid is not the
    // one the detector contracted towards. Once more about the centroid the pose
    // predicts for all five (detector_bias.h).
    const bool partial = std::any_of(pose.weight.begin(), pose.weight.end(),
                                     [](double w) { return w < 1.0; });
    if (pose.status == RangeStatus::kOk && partial) {
      Eigen::Vector2d centre = Eigen::Vector2d::Zero();
      for (const Eigen::Vector3d& x : layout) {
        const Eigen::Vector3d y = pose.cam_from_palm * x;
        centre += (obs.principal_point + obs.focal_xy.cwiseProduct(y.head<2>() / y.z())) / 5.0;
      }
      const Eigen::Vector3d normal = pose.PalmNormal();
      debiased = obs;
      RemoveDetectorBias(subject->detector_contraction_px, &debiased, &centre);
      const PalmPose again = SolvePalmPose(debiased, layout, options, &normal);
      if (again.status == RangeStatus::kOk) pose = again;
    }
  } else {
    pose = SolvePalmPose(obs, layout, options, prior_normal);
  }
  r.status = pose.status;
  r.used = pose.used;
  r.weight = pose.weight;
  if (pose.status != RangeStatus::kOk) return r;
  r.distance = pose.distance;
  r.palm_in_cam = pose.PalmCentre();
  r.palm_normal = pose.PalmNormal();
  r.rms_px = pose.rms_px;
  return r;
}

}  // namespace hoikit
