// A camera's pose from surveyed points (seed 003 B.1): points whose world positions
// are known (12 mocap markers in TACO, < 1 mm error) and whose pixels were annotated by
// hand in the camera's image. The pixels are undistorted with the camera's model
// (Camera::CamFromImg, any model), a RANSAC PnP (OpenCV's solvePnPRansac, EPnP minimal
// sets) separates the mislabelled or misclicked points, and Levenberg-Marquardt
// (cv::solvePnPRefineLM) refines the pose on the inliers; then every point's residual
// in pixels is measured at the refined pose through the full camera model, and a
// point above the threshold is named an outlier.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct SurveyedPoint {
  int id = -1;
  Eigen::Vector3d in_world = Eigen::Vector3d::Zero();  // metres
};

struct PointAnnotation {
  int id = -1;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // pixels, (0, 0) = first pixel's centre
};

struct SurveyedPnpOptions {
  // A point is an inlier when its reprojection error is below this (pixels): several
  // times a careful annotation's error, far below a mislabelled point's.
  double inlier_threshold_px = 5.0;
  // A camera with fewer inlier points than this is not located (a pose has 6 degrees
  // of freedom; 4 points are PnP's minimum and cannot show an outlier).
  int min_points = 6;
  int ransac_iterations = 500;
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct PointResidual {
  int id = -1;
  Eigen::Vector2d residual_px = Eigen::Vector2d::Zero();  // projected - annotated
  double error_px = 0.0;                                   // |residual|
  bool inlier = false;
};

struct SurveyedPose {
  bool ok = false;
  std::string failure;      // when !ok
  Rigid3d cam_from_world;   // when ok
  std::vector<PointResidual> points;  // per annotation with a surveyed id, in input order
  double rms_px = 0.0;      // over the inliers
  int inliers = 0;
  std::vector<int> outlier_ids;  // annotated points rejected, ascending
  std::vector<int> unknown_ids;  // annotated ids without a surveyed position, ascending
};

// Throws hoikit::Error (bad input) when an id repeats among the points or among the
// annotations (the message names the id). Too few points, a failed PnP or too few
// inliers are a failure of this camera (ok = false), not an exception.
SurveyedPose LocateFromSurveyedPoints(const Camera& camera,
                                      const std::vector<SurveyedPoint>& points,
                                      const std::vector<PointAnnotation>& annotations,
                                      const SurveyedPnpOptions& options = {});

}  // namespace hoikit
