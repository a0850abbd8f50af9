#include "hoikit/metrics/hand_alignment.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cassert>
#include <cmath>

#include "hoikit/core/check.h"

namespace hoikit {

void PaOptions::Check() const {
  HOIKIT_CHECK_OPTION(PaOptions, norm_epsilon,
                      norm_epsilon >= 0.0 && std::isfinite(norm_epsilon));
}

const char* PaConventionName(PaConvention convention) {
  switch (convention) {
    case PaConvention::kReflectionAllowed:
      return "freihand_reflection_allowed";
    case PaConvention::kProperRotation:
      return "proper_rotation";
  }
  return "unknown";
}

PaTransform EstimatePaTransform(const Eigen::Matrix3Xd& gt, const Eigen::Matrix3Xd& pred,
                                const PaOptions& options) {
  assert(gt.cols() == pred.cols() && gt.cols() > 0);
  PaTransform t;
  t.gt_mean = gt.rowwise().mean();
  t.pred_mean = pred.rowwise().mean();
  Eigen::Matrix3Xd g = gt.colwise() - t.gt_mean;
  Eigen::Matrix3Xd p = pred.colwise() - t.pred_mean;
  t.gt_norm = g.norm() + options.norm_epsilon;
  t.pred_norm = p.norm() + options.norm_epsilon;
  g /= t.gt_norm;
  p /= t.pred_norm;
  // scipy: u, w, vt = svd(A^T B) with A = gt rows, B = pred rows; R = u vt. With
  // columns, A^T B = G P^T.
  const Eigen::Matrix3d m = g * p.transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if (options.convention == PaConvention::kProperRotation &&
      (u * v.transpose()).determinant() < 0.0) {
    d(2, 2) = -1.0;
  }
  // Row-vector form aligned = B R^T s  <=>  column form R_col = R (rows) applied as
  // R * p. With R = U V^T (rows), aligned_col = R * p.
  t.rotation = u * d * v.transpose();
  // The sum of the (sign-corrected) singular values, sum_i d_i sigma_i =
  // trace(D U^T M V) = trace(R^T M); scipy returns w.sum().
  t.scale = (t.rotation.transpose() * m).trace();
  return t;
}

Eigen::Matrix3Xd ApplyPaTransform(const PaTransform& t, const Eigen::Matrix3Xd& pred) {
  // Same order of operations as the reference: ((p - t2) / s2) R^T * s * s1 + t1.
  Eigen::Matrix3Xd p = (pred.colwise() - t.pred_mean) / t.pred_norm;
  Eigen::Matrix3Xd out = (t.rotation * p) * t.scale;
  out *= t.gt_norm;
  out.colwise() += t.gt_mean;
  return out;
}

Eigen::Matrix3Xd AlignPa(const Eigen::Matrix3Xd& gt, const Eigen::Matrix3Xd& pred,
                         const PaOptions& options) {
  return ApplyPaTransform(EstimatePaTransform(gt, pred, options), pred);
}

Eigen::Matrix3Xd AlignByKeypointTransform(const PaTransform& t,
                                          const Eigen::Matrix3Xd& vertices) {
  const Eigen::Vector3d mean = vertices.rowwise().mean();
  const Eigen::Matrix3Xd centred = vertices.colwise() - mean;
  Eigen::Matrix3Xd out = (t.rotation * centred) * t.scale * t.gt_norm;
  out.colwise() += (t.gt_mean - t.pred_mean) + mean;
  return out;
}

Eigen::Matrix3Xd AlignScaleTranslation(const Eigen::Matrix3Xd& gt,
                                       const Eigen::Matrix3Xd& pred, int root,
                                       int bone_end) {
  Eigen::Matrix3Xd p = pred;
  const double s = (p.col(bone_end) - p.col(root)).norm();
  if (s > 0.0) p /= s;
  const double s_gt = (gt.col(bone_end) - gt.col(root)).norm();
  p *= s_gt;
  const Eigen::Vector3d p_root = p.col(root);
  p.colwise() -= p_root;
  p.colwise() += gt.col(root);
  return p;
}

}  // namespace hoikit
