#include "hoikit/object_pose/pose_ambiguity.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace hoikit {
namespace {

struct PlaneFit {
  Eigen::Vector3d centroid;
  Eigen::Vector3d normal;      // unit, direction of the smallest extent
  Eigen::Vector3d singular;    // descending
};

PlaneFit FitPlane(const std::vector<Eigen::Vector3d>& points) {
  PlaneFit fit;
  fit.centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) fit.centroid += p;
  fit.centroid /= static_cast<double>(points.size());
  Eigen::Matrix3Xd centred(3, points.size());
  for (std::size_t i = 0; i < points.size(); ++i) centred.col(i) = points[i] - fit.centroid;
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred, Eigen::ComputeFullU);
  fit.singular = svd.singularValues();
  fit.normal = svd.matrixU().col(2);
  return fit;
}

}  // namespace

double ThinnestToWidest(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return 0.0;
  const PlaneFit fit = FitPlane(points);
  return fit.singular[0] > 0.0 ? fit.singular[2] / fit.singular[0] : 0.0;
}

std::optional<Rigid3d> MirroredStart(const std::vector<Eigen::Vector3d>& points_in_object,
                                     const Rigid3d& cam_from_object,
                                     double min_angle_rad) {
  if (points_in_object.size() < 3) return std::nullopt;
  const PlaneFit fit = FitPlane(points_in_object);
  const Eigen::Vector3d centroid_in_cam = cam_from_object * fit.centroid;
  const Eigen::Vector3d sight = centroid_in_cam.normalized();
  Eigen::Vector3d normal = cam_from_object.rotation * fit.normal;
  if (normal.dot(sight) < 0.0) normal = -normal;  // either sign names the plane
  const Eigen::Vector3d mirrored = 2.0 * normal.dot(sight) * sight - normal;
  const double angle = std::acos(std::clamp(normal.dot(mirrored), -1.0, 1.0));
  if (angle < min_angle_rad) return std::nullopt;
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(normal, mirrored);
  const Eigen::Quaterniond rotation = turn * cam_from_object.rotation;
  return Rigid3d(rotation, centroid_in_cam - rotation * fit.centroid);
}

}  // namespace hoikit
