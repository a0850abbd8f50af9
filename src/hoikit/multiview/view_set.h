// ViewSet: the cameras of a rig prepared for fast per-point work (projection of a
// 3D point into every view, many times per keypoint inside RANSAC).
//
// Frames: points are in the rig frame (the box frame of an acquisition box); each view
// holds cam_from_rig as a rotation matrix and a translation, so a projection is one
// 3x3 product and the camera model's distortion (camera_models.h). Pixels follow the
// OpenCV convention.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/camera/rig.h"

namespace hoikit {

struct View {
  std::string name;
  Camera camera;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // of cam_from_rig
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // of cam_from_rig, metres
  Eigen::Matrix<double, 3, 4> cam_from_rig = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Vector3d center_in_rig = Eigen::Vector3d::Zero();  // camera centre, metres
};

struct ViewSet {
  std::vector<View> views;  // the rig's cameras, in the rig's order

  static ViewSet FromRig(const Rig& rig);
  int size() const { return static_cast<int>(views.size()); }
  // Index of the camera called `name`, or -1.
  int Find(const std::string& name) const;
};

// Pixel of point_in_rig in `view`. False (pixel untouched) when the point is not at
// least `min_depth` metres in front of the camera.
bool ProjectToView(const View& view, const Eigen::Vector3d& point_in_rig,
                   Eigen::Vector2d* pixel, double min_depth = 1e-6);

}  // namespace hoikit
