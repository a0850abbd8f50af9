// Procrustes / Umeyama alignment of two corresponding 3D point sets: the similarity (or
// rigid transform) target_from_source minimising sum_i |target_i - (s R source_i + t)|^2.
//
// Reference: S. Umeyama, "Least-squares estimation of transformation parameters between
// two point patterns", IEEE TPAMI 13(4), 1991 — Eq. 38-42 (covariance, its SVD, the sign
// matrix S, R = U S V^T, s = tr(D S) / sigma_source^2, t = mu_target - s R mu_source).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace hoikit {

// A similarity transform target_from_source: x_in_target = scale * rotation *
// x_in_source + translation. `rotation` is orthonormal; its determinant is +1 unless
// reflections were allowed in AlignPoints, when it may be -1.
struct Sim3d {
  double scale = 1;                                        // dimensionless, > 0
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // orthonormal
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // target units (metres)

  Eigen::Vector3d operator*(const Eigen::Vector3d& x_in_source) const;
  // source_from_target.
  Sim3d Inverse() const;
  // The 4x4 matrix [s R t; 0 1].
  Eigen::Matrix4d ToMatrix4() const;
};

struct AlignmentOptions {
  // Estimate the scale s (Umeyama's similarity). When false, s = 1 and the result is the
  // rigid transform (Kabsch) — use it when both sets are in metres.
  bool estimate_scale = true;
  // Allow an improper "rotation" (det -1, a reflection). Off by default: a mirrored fit
  // is almost always a wrong correspondence. When the points are planar the mirror image
  // across the plane fits exactly as well, and the proper rotation is returned.
  bool allow_reflection = false;

  // Every combination of the fields is valid; kept for the Options/Check() convention.
  void Check() const;
};

// target_from_source from columns of corresponding points (source.col(i) <->
// target.col(i)). Returns nullopt when the alignment is not determined: fewer than 3
// points, all source or all target points coincident, or either set collinear (rotation
// about the line undetermined), judged relative to kAlignmentRankTolerance. Throws
// hoikit::Error (kInternal) when the sizes differ — a programmer's mistake — and
// hoikit::Error (kBadInput) when a coordinate is not finite.
std::optional<Sim3d> AlignPoints(const Eigen::Matrix3Xd& source,
                                 const Eigen::Matrix3Xd& target,
                                 const AlignmentOptions& options = {});

// A set is degenerate when its second singular value of the cross-covariance is below
// this fraction of the first (collinear or coincident points, up to double rounding of
// coordinates ~1e-16 relative, with a wide margin).
inline constexpr double kAlignmentRankTolerance = 1e-10;

// Root-mean-square of |target_i - sim * source_i|, target units.
double AlignmentRmsError(const Sim3d& target_from_source, const Eigen::Matrix3Xd& source,
                         const Eigen::Matrix3Xd& target);

}  // namespace hoikit
