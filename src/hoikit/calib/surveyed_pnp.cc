#include "hoikit/calib/surveyed_pnp.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <set>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

Rigid3d PoseFromVectors(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  cv::cv2eigen(r, rotation);
  return Rigid3d(rotation, Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1),
                                           tvec.at<double>(2)));
}

}  // namespace

void SurveyedPnpOptions::Check() const {
  if (!(inlier_threshold_px > 0.0)) ThrowUsage("inlier_threshold_px must be > 0 pixels");
  if (min_points < 4) ThrowUsage("min_points must be >= 4");
  if (ransac_iterations < 1) ThrowUsage("ransac_iterations must be >= 1");
}

SurveyedPose LocateFromSurveyedPoints(const Camera& camera,
                                      const std::vector<SurveyedPoint>& points,
                                      const std::vector<PointAnnotation>& annotations,
                                      const SurveyedPnpOptions& options) {
  options.Check();
  std::map<int, Eigen::Vector3d> world;
  for (const SurveyedPoint& p : points) {
    if (!world.emplace(p.id, p.in_world).second) {
      ThrowBadInput("surveyed point id " + std::to_string(p.id) + " appears twice");
    }
  }
  std::set<int> seen;
  SurveyedPose out;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> normalised;
  std::vector<cv::Point2d> pixels;
  std::vector<int> used;  // annotation index per correspondence
  for (std::size_t i = 0; i < annotations.size(); ++i) {
    const PointAnnotation& a = annotations[i];
    if (!seen.insert(a.id).second) {
      ThrowBadInput("annotated point id " + std::to_string(a.id) + " appears twice");
    }
    const auto it = world.find(a.id);
    if (it == world.end()) {
      out.unknown_ids.push_back(a.id);
      continue;
    }
    const std::optional<Eigen::Vector2d> ray = camera.CamFromImg(a.pixel);
    if (!ray) continue;  // outside the model's invertible region: cannot be used
    object.emplace_back(it->second.x(), it->second.y(), it->second.z());
    normalised.emplace_back(ray->x(), ray->y());
    pixels.emplace_back(a.pixel.x(), a.pixel.y());
    used.push_back(static_cast<int>(i));
  }
  std::sort(out.unknown_ids.begin(), out.unknown_ids.end());
  const int n = static_cast<int>(object.size());
  if (n < options.min_points) {
    out.failure = std::to_string(n) + " annotated points have surveyed positions; at least " +
                  std::to_string(options.min_points) + " are needed";
    return out;
  }
  // Thresholds in normalised coordinates: pixels over the focal length.
  const double focal = 0.5 * (camera.fx() + camera.fy());
  const cv::Mat identity = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  bool solved = false;
  try {
    solved = cv::solvePnPRansac(object, normalised, identity, cv::noArray(), rvec, tvec,
                                false, options.ransac_iterations,
                                options.inlier_threshold_px / focal, 0.999, inliers,
                                cv::SOLVEPNP_EPNP);
  } catch (const cv::Exception& e) {
    solved = false;
  }
  if (!solved || static_cast<int>(inliers.size()) < options.min_points) {
    out.failure = "no pose explains " + std::to_string(options.min_points) +
                  " of the " + std::to_string(n) + " points within " +
                  std::to_string(options.inlier_threshold_px) + " px";
    return out;
  }
  // Refine on the inliers, reselect them at the refined pose, refine once more. The
  // OpenCV models are refined on the pixels themselves (the maximum-likelihood pose
  // under pixel noise); the fisheye model, which cv::solvePnPRefineLM does not take,
  // on the undistorted coordinates.
  const bool in_pixels = camera.model != CameraModel::kFisheye;
  cv::Mat camera_matrix, distortion;
  cv::eigen2cv(camera.CameraMatrix(), camera_matrix);
  distortion = cv::Mat(camera.Distortion(), true);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<cv::Point3d> in_object;
    std::vector<cv::Point2d> in_image;
    for (int k : inliers) {
      in_object.push_back(object[k]);
      in_image.push_back(in_pixels ? pixels[k] : normalised[k]);
    }
    if (in_pixels) {
      cv::solvePnPRefineLM(in_object, in_image, camera_matrix, distortion, rvec, tvec);
    } else {
      cv::solvePnPRefineLM(in_object, in_image, identity, cv::noArray(), rvec, tvec);
    }
    const Rigid3d pose = PoseFromVectors(rvec, tvec);
    inliers.clear();
    out.points.clear();
    double sum_squares = 0.0;
    for (int k = 0; k < n; ++k) {
      PointResidual r;
      r.id = annotations[used[k]].id;
      const Eigen::Vector3d x = pose * Eigen::Vector3d(object[k].x, object[k].y, object[k].z);
      if (x.z() > 0.0) {
        r.residual_px = camera.ImgFromCam(x) - annotations[used[k]].pixel;
        r.error_px = r.residual_px.norm();
      } else {
        r.error_px = std::numeric_limits<double>::infinity();
      }
      r.inlier = r.error_px < options.inlier_threshold_px;
      if (r.inlier) {
        inliers.push_back(k);
        sum_squares += r.error_px * r.error_px;
      }
      out.points.push_back(r);
    }
    out.cam_from_world = pose;
    out.inliers = static_cast<int>(inliers.size());
    out.rms_px = out.inliers > 0 ? std::sqrt(sum_squares / out.inliers) : 0.0;
    if (out.inliers < options.min_points) break;
  }
  out.outlier_ids.clear();
  for (const PointResidual& r : out.points) {
    if (!r.inlier) out.outlier_ids.push_back(r.id);
  }
  std::sort(out.outlier_ids.begin(), out.outlier_ids.end());
  if (out.inliers < options.min_points) {
    out.failure = "only " + std::to_string(out.inliers) + " points are within " +
                  std::to_string(options.inlier_threshold_px) + " px of the refined pose";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace hoikit
