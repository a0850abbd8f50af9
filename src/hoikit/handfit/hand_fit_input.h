// What a multi-view hand fit sees of one hand in one frame: the cameras (a pinhole
// cam_from_rig and focal lengths, applied to undistorted normalised coordinates, so
// any lens model of camera/ works), the 2D keypoints with the mask of seed 003's
// RANSAC (Eq. 6's valid_c[i]), and the triangulated 3D keypoints (Eq. 7). Rig frame,
// metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "hoikit/hand/skeleton.h"

namespace hoikit {

struct FitCamera {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // of cam_from_rig
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // of cam_from_rig, metres
  double fx = 1.0, fy = 1.0;  // pixels per unit of normalised coordinate
};

struct FitObservation {
  int camera = 0;                                        // index into the cameras
  int keypoint = 0;                                      // hoikit order (skeleton.h)
  Eigen::Vector2d normalised = Eigen::Vector2d::Zero();  // undistorted (X/Z, Y/Z)
  double score = 1.0;  // detector confidence in (0, 1]: the observation's weight
  bool valid = true;   // kept by the triangulation (Eq. 6's valid_c[i] = 1)
};

struct HandFitFrame {
  double t = 0.0;  // seconds (not used by the losses; kept for the outputs)
  std::vector<FitObservation> observations;  // valid ones and (optionally) the others
  std::array<std::optional<Eigen::Vector3d>, kNumHandKeypoints> keypoints3d;
};

}  // namespace hoikit
