// The alignments applied before the "PA" and "scale-translation" hand errors, with the
// exact conventions of the benchmarks' own evaluation scripts:
//
// - FreiHAND / HO-3D / DexYCB `align_w_scale(gt, pred)`: centre both sets on their
//   means, divide each by its Frobenius norm plus 1e-8 (in the file's unit), solve the
//   orthogonal Procrustes problem (scipy.linalg.orthogonal_procrustes: R = U V^T from
//   the SVD of G P^T, scale = sum of singular values) WITHOUT forcing det(R) = +1, so a
//   mirrored prediction is aligned by a reflection; then rescale by the ground truth's
//   norm and move onto its mean. `proper_rotation` gives the det = +1 variant.
// - FreiHAND / HO-3D `align_by_trafo(verts, trafo)`: the keypoint transform applied to a
//   vertex set whose size differs from the ground truth's. The reference centres the
//   vertices on their own mean and does not divide by the prediction's norm; we
//   reproduce that verbatim so the numbers match (see AlignByKeypointTransform).
// - HO-3D `align_sc_tr(gt, pred)`: scale the prediction so that the bone wrist ->
//   middle MCP has the ground truth's length, then put its wrist on the ground truth's.
//
// Points are columns (3xN), in metres unless said otherwise.
#pragma once

#include <Eigen/Core>

namespace hoikit {

enum class PaConvention {
  kReflectionAllowed,  // FreiHAND's align_w_scale, the benchmarks' default
  kProperRotation,     // det(R) = +1 (Umeyama with the reflection fix)
};

// "freihand_reflection_allowed" or "proper_rotation", for summaries.
const char* PaConventionName(PaConvention convention);

struct PaOptions {
  PaConvention convention = PaConvention::kReflectionAllowed;
  // Added to each Frobenius norm before dividing, as the reference does (1e-8 in the
  // unit of the data: 1e-8 m for FreiHAND / HO-3D, 1e-8 mm = 1e-11 m for DexYCB).
  double norm_epsilon = 1e-8;

  // Throws hoikit::Error (kUsage) unless 0 <= norm_epsilon < infinity.
  void Check() const;
};

// What align_w_scale estimates: aligned = scale * gt_norm * R * (p - pred_mean) /
// pred_norm + gt_mean.
struct PaTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // may have det -1
  double scale = 1.0;      // sum of singular values (of the normalised problem)
  double gt_norm = 1.0;    // s1: ||gt - mean||_F + epsilon
  double pred_norm = 1.0;  // s2: ||pred - mean||_F + epsilon
  Eigen::Vector3d gt_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d pred_mean = Eigen::Vector3d::Zero();
};

// Estimates the transform that aligns `pred` onto `gt` (same number of columns, >= 1).
PaTransform EstimatePaTransform(const Eigen::Matrix3Xd& gt, const Eigen::Matrix3Xd& pred,
                                const PaOptions& options = {});

// Applies `t` to the set it was estimated from (align_w_scale's output).
Eigen::Matrix3Xd ApplyPaTransform(const PaTransform& t, const Eigen::Matrix3Xd& pred);

// align_w_scale(gt, pred): EstimatePaTransform then ApplyPaTransform.
Eigen::Matrix3Xd AlignPa(const Eigen::Matrix3Xd& gt, const Eigen::Matrix3Xd& pred,
                         const PaOptions& options = {});

// FreiHAND's align_by_trafo(verts, trafo): R * (v - mean(v)) * scale * gt_norm +
// (gt_mean - pred_mean) + mean(v), with the keypoint transform `t`. Note: no division
// by pred_norm and a rotation about the vertices' own mean, exactly as the reference.
Eigen::Matrix3Xd AlignByKeypointTransform(const PaTransform& t,
                                          const Eigen::Matrix3Xd& vertices);

// HO-3D's align_sc_tr(gt, pred) on 21 keypoints in hoikit order; `root` and `bone_end`
// name the bone used for the scale (HO-3D's joints 0 and 4 in MANO order are the wrist
// and the middle MCP, hoikit's 0 and 9). A zero-length predicted bone leaves the scale
// unchanged, as the reference does.
Eigen::Matrix3Xd AlignScaleTranslation(const Eigen::Matrix3Xd& gt,
                                       const Eigen::Matrix3Xd& pred, int root = 0,
                                       int bone_end = 9);

}  // namespace hoikit
