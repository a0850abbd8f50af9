#include "hoikit/geometry/procrustes.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

Eigen::Vector3d Sim3d::operator*(const Eigen::Vector3d& x_in_source) const {
  return scale * (rotation * x_in_source) + translation;
}

Sim3d Sim3d::Inverse() const {
  // x_s = (1/s) R^T (x_t - t); R^{-1} = R^T also for a reflection.
  Sim3d inverse;
  inverse.scale = 1.0 / scale;
  inverse.rotation = rotation.transpose();
  inverse.translation = -(inverse.rotation * translation) / scale;
  return inverse;
}

Eigen::Matrix4d Sim3d::ToMatrix4() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

void AlignmentOptions::Check() const {}

std::optional<Sim3d> AlignPoints(const Eigen::Matrix3Xd& source,
                                 const Eigen::Matrix3Xd& target,
                                 const AlignmentOptions& options) {
  options.Check();
  if (source.cols() != target.cols()) {
    throw Error(ErrorKind::kInternal,
                "AlignPoints: source has " + std::to_string(source.cols()) +
                    " points but target has " + std::to_string(target.cols()),
                {}, "pass corresponding points, one column each");
  }
  if (!source.allFinite() || !target.allFinite()) {
    ThrowBadInput("AlignPoints: a point coordinate is NaN or infinite", {},
                  "drop the points that were not measured");
  }
  const Eigen::Index n = source.cols();
  if (n < 3) {
    return std::nullopt;
  }

  // Umeyama Eq. 34-36, 38: means, source variance, cross-covariance.
  const Eigen::Vector3d mean_source = source.rowwise().mean();
  const Eigen::Vector3d mean_target = target.rowwise().mean();
  const Eigen::Matrix3Xd centred_source = source.colwise() - mean_source;
  const Eigen::Matrix3Xd centred_target = target.colwise() - mean_target;
  const double inv_n = 1.0 / static_cast<double>(n);
  const double variance_source = centred_source.squaredNorm() * inv_n;
  const double variance_target = centred_target.squaredNorm() * inv_n;
  // Coincident points: spread at the rounding level of the coordinates.
  const auto coincident = [](double variance, const Eigen::Vector3d& mean) {
    const double extent = kAlignmentRankTolerance * (1.0 + mean.norm());
    return variance <= extent * extent;
  };
  if (coincident(variance_source, mean_source) ||
      coincident(variance_target, mean_target)) {
    return std::nullopt;
  }
  const Eigen::Matrix3d covariance = centred_target * centred_source.transpose() * inv_n;

  Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d& d = svd.singularValues();  // descending, >= 0
  // Rank < 2 (collinear or uncorrelated sets): the rotation is not determined.
  if (!(d(1) > kAlignmentRankTolerance * d(0))) {
    return std::nullopt;
  }
  const bool planar = d(2) <= kAlignmentRankTolerance * d(0);

  // Umeyama Eq. 39/43: S = diag(1, 1, -1) when a proper rotation is required and U V^T
  // would be a reflection. With reflections allowed the unconstrained optimum U V^T is
  // taken, except for planar sets, where the sign of the third singular vectors is
  // arbitrary and the proper rotation fits equally well.
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  Eigen::Vector3d s = Eigen::Vector3d::Ones();
  if ((!options.allow_reflection || planar) && u.determinant() * v.determinant() < 0) {
    s(2) = -1.0;
  }

  Sim3d result;
  result.rotation = u * s.asDiagonal() * v.transpose();
  // Umeyama Eq. 42: s = tr(D S) / sigma_source^2.
  result.scale = options.estimate_scale ? d.dot(s) / variance_source : 1.0;
  // d0 + d1 +- d2 > 0 when rank >= 2, so this only guards against rounding.
  if (!(result.scale > 0.0)) {
    return std::nullopt;
  }
  // Umeyama Eq. 41.
  result.translation = mean_target - result.scale * (result.rotation * mean_source);
  return result;
}

double AlignmentRmsError(const Sim3d& target_from_source, const Eigen::Matrix3Xd& source,
                         const Eigen::Matrix3Xd& target) {
  if (source.cols() != target.cols()) {
    throw Error(ErrorKind::kInternal, "AlignmentRmsError: point counts differ");
  }
  if (source.cols() == 0) {
    return 0.0;
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < source.cols(); ++i) {
    sum += (target.col(i) - target_from_source * Eigen::Vector3d(source.col(i)))
               .squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(source.cols()));
}

}  // namespace hoikit
