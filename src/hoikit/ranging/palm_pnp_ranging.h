// hoikit's model end to end for one frame: the palm layout to use (the subject's
// calibration, else the detection's world landmarks, else the average hand), the
// detector's size bias removed as the subject's calibration says (detector_bias.h), the
// robust palm pose, and the distance. Per-frame cost is a few microseconds (bench/
// ranging_bench.cc), so it can run on every frame of a 60 Hz stream.
#pragma once

#include <Eigen/Core>
#include <array>

#include "hoikit/ranging/palm_pose.h"
#include "hoikit/ranging/virtual_hand.h"

namespace hoikit {

enum class LayoutSource { kSubject, kWorldLandmarks, kAverageHand };
std::string_view LayoutSourceName(LayoutSource source);  // "subject", ...

struct HoikitRange {
  RangeStatus status = RangeStatus::kNoSolution;
  double distance = 0.0;                                  // metres
  Eigen::Vector3d palm_in_cam = Eigen::Vector3d::Zero();  // metres
  Eigen::Vector3d palm_normal = Eigen::Vector3d::Zero();  // palmar, camera frame
  int used = 0;
  std::array<double, 5> weight{};  // per palm keypoint (PalmPose::weight)
  double rms_px = 0.0;
  LayoutSource layout = LayoutSource::kAverageHand;
};

// The average hand's palm layout in the PalmCalibration::layout convention.
std::array<Eigen::Vector3d, 5> AveragePalmLayout(HandSide side);

// `subject` may be null. A subject calibrated on the other hand is mirrored. With the
// subject's detector contraction: removed about the usable palm keypoints' centroid,
// and, when a palm keypoint was missing, muted by its score or rejected, removed again
// about the centroid of all five as the first pose projects them (the detector
// contracts towards the full palm's centroid) and solved once more: occluded frames
// cost two solves. Seed 0, occlusion: 2.43 → 2.30 % MRE (docs/ranging.md).
HoikitRange RangeHoikit(const PalmObservation& obs, const PalmCalibration* subject,
                        const PalmPoseOptions& options = {},
                        const Eigen::Vector3d* prior_normal = nullptr);

}  // namespace hoikit
