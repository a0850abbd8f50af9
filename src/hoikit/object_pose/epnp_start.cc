#include "hoikit/object_pose/epnp_start.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace hoikit {
namespace {

bool Solve(const std::vector<cv::Point3d>& object, const std::vector<cv::Point2d>& image,
           Rigid3d* cam_from_object) {
  cv::Mat rvec, tvec;
  try {
    if (!cv::solvePnP(object, image, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvec,
                      tvec, false, cv::SOLVEPNP_EPNP)) {
      return false;
    }
  } catch (const cv::Exception&) {
    return false;  // a degenerate subset
  }
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i) {
    t[i] = tvec.at<double>(i);
    for (int j = 0; j < 3; ++j) r(i, j) = rotation.at<double>(i, j);
  }
  if (!r.allFinite() || !t.allFinite()) return false;
  *cam_from_object = Rigid3d(r, t);
  for (const cv::Point3d& p : object) {
    if (!((*cam_from_object * Eigen::Vector3d(p.x, p.y, p.z)).z() > 0.0)) return false;
  }
  return true;
}

}  // namespace

std::vector<Rigid3d> EpnpStarts(const std::vector<Eigen::Vector3d>& points_in_object,
                                const std::vector<Eigen::Vector2d>& normalised) {
  const int n = static_cast<int>(points_in_object.size());
  std::vector<Rigid3d> starts;
  const int subsets = n >= 6 ? n + 1 : (n >= 4 ? 1 : 0);
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (int left_out = -1; left_out < subsets - 1; ++left_out) {
    object.clear();
    image.clear();
    for (int i = 0; i < n; ++i) {
      if (i == left_out) continue;
      object.emplace_back(points_in_object[i].x(), points_in_object[i].y(),
                          points_in_object[i].z());
      image.emplace_back(normalised[i].x(), normalised[i].y());
    }
    Rigid3d pose;
    if (Solve(object, image, &pose)) starts.push_back(pose);
  }
  return starts;
}

}  // namespace hoikit
