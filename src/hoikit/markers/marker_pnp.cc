#include "hoikit/markers/marker_pnp.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <set>

#include "hoikit/geometry/pose_block.h"
#include "hoikit/calib/reprojection_cost.h"
#include "hoikit/core/check.h"

namespace hoikit {
namespace {

// Both IPPE poses of one marker, from its undistorted (normalised) corners.
std::vector<Rigid3d> IppePoses(const Camera& camera, const MarkerCorrespondence& c) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (int k = 0; k < 4; ++k) {
    const auto ray = camera.CamFromImg(c.corners_px[k]);
    if (!ray) return {};
    object.emplace_back(c.corners_in_world[k].x(), c.corners_in_world[k].y(),
                        c.corners_in_world[k].z());
    image.emplace_back(ray->x(), ray->y());
  }
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(object, image, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvecs,
                        tvecs, false, cv::SOLVEPNP_IPPE);
  } catch (const cv::Exception&) {
    return {};  // degenerate corners (collinear after a misdetection)
  }
  std::vector<Rigid3d> poses;
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    cv::Mat r;
    cv::Rodrigues(rvecs[i], r);
    Eigen::Matrix3d rotation;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) rotation(a, b) = r.at<double>(a, b);
    }
    const cv::Mat& t = tvecs[i];
    poses.emplace_back(
        rotation, Eigen::Vector3d(t.at<double>(0), t.at<double>(1), t.at<double>(2)));
  }
  return poses;
}

// Pose-only refinement on the inliers, intrinsics fixed, Huber loss of 1 px.
Rigid3d RefinePose(const Camera& camera, const std::vector<MarkerCorrespondence>& markers,
                   const std::vector<bool>& inlier, const Rigid3d& initial) {
  std::vector<double> params = camera.params;
  PoseBlock pose(initial);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::HuberLoss loss(1.0);
  ceres::EigenQuaternionManifold manifold;
  for (std::size_t m = 0; m < markers.size(); ++m) {
    if (!inlier[m]) continue;
    for (int k = 0; k < 4; ++k) {
      problem.AddResidualBlock(
          CreateReprojectionCost(camera.model, markers[m].corners_px[k],
                                 markers[m].corners_in_world[k]),
          &loss, params.data(), pose.q, pose.t);
    }
  }
  if (problem.NumResidualBlocks() == 0) return initial;
  problem.SetParameterBlockConstant(params.data());
  problem.SetManifold(pose.q, &manifold);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return pose.ToRigid3d();
}

}  // namespace

void MarkerPnpOptions::Check() const {
  HOIKIT_CHECK_OPTION(MarkerPnpOptions, inlier_threshold_px, inlier_threshold_px > 0.0);
  HOIKIT_CHECK_OPTION(MarkerPnpOptions, max_hypotheses, max_hypotheses >= 1);
}

double MarkerRmsPx(const Camera& camera, const Rigid3d& cam_from_world,
                   const MarkerCorrespondence& c) {
  double sum_sq = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d x_in_cam = cam_from_world * c.corners_in_world[k];
    if (!(x_in_cam.z() > 1e-9)) return std::numeric_limits<double>::infinity();
    sum_sq += (camera.ImgFromCam(x_in_cam) - c.corners_px[k]).squaredNorm();
  }
  return std::sqrt(sum_sq / 4.0);
}

MarkerPnpResult EstimatePoseFromMarkers(const Camera& camera,
                                        const std::vector<MarkerCorrespondence>& markers,
                                        const MarkerPnpOptions& options) {
  options.Check();
  MarkerPnpResult result;
  result.inlier.assign(markers.size(), false);
  const double th2 = options.inlier_threshold_px * options.inlier_threshold_px;
  // MSAC cost of a pose over every observation: inliers count their squared RMS,
  // outliers the squared threshold.
  auto cost = [&](const Rigid3d& pose) {
    double total = 0.0;
    for (const MarkerCorrespondence& c : markers) {
      const double rms = MarkerRmsPx(camera, pose, c);
      total += std::min(rms * rms, th2);
    }
    return total;
  };
  // Hypotheses: each distinct id once (its first observation), then the rest.
  std::vector<std::size_t> order;
  std::set<int> seen;
  for (std::size_t m = 0; m < markers.size(); ++m) {
    if (seen.insert(markers[m].id).second) order.push_back(m);
  }
  if (static_cast<int>(order.size()) > options.max_hypotheses) {
    order.resize(options.max_hypotheses);
  }
  double best_cost = std::numeric_limits<double>::infinity();
  Rigid3d best;
  for (std::size_t m : order) {
    for (const Rigid3d& pose : IppePoses(camera, markers[m])) {
      const double c = cost(pose);
      if (c < best_cost) {
        best_cost = c;
        best = pose;
      }
    }
  }
  if (!std::isfinite(best_cost)) return result;
  auto mark_inliers = [&](const Rigid3d& pose) {
    result.num_inliers = 0;
    for (std::size_t m = 0; m < markers.size(); ++m) {
      result.inlier[m] =
          MarkerRmsPx(camera, pose, markers[m]) < options.inlier_threshold_px;
      result.num_inliers += result.inlier[m];
    }
  };
  mark_inliers(best);
  if (result.num_inliers == 0) return result;
  // Refine, re-select inliers at the better pose, refine again.
  for (int round = 0; round < 2; ++round) {
    best = RefinePose(camera, markers, result.inlier, best);
    mark_inliers(best);
  }
  result.ok = result.num_inliers > 0;
  result.cam_from_world = best;
  double sum_sq = 0.0;
  for (std::size_t m = 0; m < markers.size(); ++m) {
    if (!result.inlier[m]) continue;
    const double rms = MarkerRmsPx(camera, best, markers[m]);
    sum_sq += rms * rms;
  }
  result.rms_px = result.num_inliers > 0 ? std::sqrt(sum_sq / result.num_inliers) : 0.0;
  return result;
}

}  // namespace hoikit
