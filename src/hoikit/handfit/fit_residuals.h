// The residuals of the multi-view hand fit (hand_fit.h) besides the keypoint terms
// (Eq. 6 and 7: keypoint_cost.h), as Ceres autodiff functors over the parameter blocks
// of one frame: global rotation (3, angle-axis, radians), hand pose (45: axis-angles,
// or PCA coefficients in the first entries), shape (kFitShape betas) and translation
// (3, metres). Each term is divided by its standard deviation, so the squared
// residuals are the seed's losses (C.3, Eq. 8-11) in units of their noise.
#pragma once

#include <ceres/rotation.h>

#include <array>
#include <cmath>
#include <vector>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/handfit/angle_limits.h"
#include "hoikit/handfit/contact.h"
#include "hoikit/handfit/hand_fit_input.h"
#include "hoikit/handfit/keypoint_cost.h"

namespace hoikit {

// Eq. 8, squared: per joint and axis the hinge (radians) / sigma_rad.
struct AngleLimitResidual {
  const HandMeshModel* model = nullptr;
  HandPoseSpace space;
  const AngleLimits* limits = nullptr;
  double sigma_rad = 0.02;

  template <typename T>
  bool operator()(const T* pose, T* residuals) const {
    const T zero[3] = {T(0.0), T(0.0), T(0.0)};
    const auto full = FullHandPose(*model, space, zero, pose);
    for (int j = 0; j < kMeshJoints - 1; ++j) {
      const JointLimits& l = (*limits)[j];
      for (int a = 0; a < 3; ++a) {
        T value = T(0.0);
        for (int k = 0; k < 3; ++k) value += l.axes(a, k) * full(3 + 3 * j + k);
        T excess = T(0.0);
        if (value < T(l.lower(a))) excess = T(l.lower(a)) - value;
        if (value > T(l.upper(a))) excess = value - T(l.upper(a));
        residuals[3 * j + a] = excess / sigma_rad;
      }
    }
    return true;
  }
};

// Eq. 9's first part: the wrist translation's change between frames (metres /
// sigma_m).
struct TranslationStepResidual {
  double sigma_m = 0.01;
  template <typename T>
  bool operator()(const T* previous, const T* current, T* residuals) const {
    for (int i = 0; i < 3; ++i) residuals[i] = (current[i] - previous[i]) / sigma_m;
    return true;
  }
};

// Eq. 9's second part for the hand pose: (theta_i - theta_{i-1}) - (theta_{i-1} -
// theta_{i-2}), radians (or PCA units) / sigma.
struct PoseAccelerationResidual {
  int size = kMeshHandPoseDims;
  double sigma = 0.05;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* residuals) const {
    for (int i = 0; i < size; ++i) residuals[i] = (c[i] - T(2.0) * b[i] + a[i]) / sigma;
    return true;
  }
};

// Eq. 9's second part for the global rotation, without angle-axis wrap-around: the
// change of the relative rotation, log(R_b^T R_c) - log(R_a^T R_b), radians / sigma.
struct RotationAccelerationResidual {
  double sigma_rad = 0.05;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* residuals) const {
    T ra[9], rb[9], rc[9];
    ceres::AngleAxisToRotationMatrix(a, ceres::ColumnMajorAdapter3x3(ra));
    ceres::AngleAxisToRotationMatrix(b, ceres::ColumnMajorAdapter3x3(rb));
    ceres::AngleAxisToRotationMatrix(c, ceres::ColumnMajorAdapter3x3(rc));
    const Eigen::Map<const Eigen::Matrix<T, 3, 3>> A(ra), B(rb), C(rc);
    const Eigen::Matrix<T, 3, 3> ab = A.transpose() * B, bc = B.transpose() * C;
    T w1[3], w2[3];
    ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(ab.data()), w1);
    ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(bc.data()), w2);
    for (int i = 0; i < 3; ++i) residuals[i] = (w2[i] - w1[i]) / sigma_rad;
    return true;
  }
};

// The shape prior: betas / sigma (MANO's betas are in standard deviations).
struct ShapePriorResidual {
  double sigma = 1.0;
  template <typename T>
  bool operator()(const T* shape, T* residuals) const {
    for (int i = 0; i < kFitShape; ++i) residuals[i] = shape[i] / sigma;
    return true;
  }
};

// Eq. 10 and 11 for one frame with fixed pairs: per pair the penetration depth
// (metres / sigma_m, 0 outside) and, for attracted pairs, the offset to the object
// vertex (metres / attraction_sigma_m).
struct ContactResidual {
  const HandMeshModel* model = nullptr;
  HandPoseSpace space;
  const std::vector<ContactPair>* pairs = nullptr;
  double penetration_sigma_m = 0.0001, attraction_sigma_m = 0.005;
  bool use_penetration = true, use_attraction = true;

  int NumResiduals() const {
    int n = 0;
    for (const ContactPair& p : *pairs) n += p.attract ? 4 : 1;
    return n;
  }

  template <typename T>
  bool operator()(const T* rotation, const T* pose, const T* shape, const T* translation,
                  T* residuals) const {
    const auto full = FullHandPose(*model, space, rotation, pose);
    const PosedHandSkeleton<T> skeleton =
        PoseHandSkeleton(*model, full.data(), shape, translation);
    T* r = residuals;
    for (const ContactPair& p : *pairs) {
      const Vector3T<T> v = PosedHandVertex(*model, skeleton, shape, p.hand_vertex);
      const Vector3T<T> d = v - p.object_point.cast<T>();
      const T depth = -(p.object_normal.cast<T>().dot(d));
      *r++ = use_penetration && depth > T(0.0) ? depth / penetration_sigma_m : T(0.0);
      if (p.attract) {
        for (int i = 0; i < 3; ++i) *r++ = use_attraction ? d(i) / attraction_sigma_m : T(0.0);
      }
    }
    return true;
  }
};

// The fingertip contact term (hand_fit.h use_tip_contact) for one frame with fixed
// contacts: per tip the signed distance to its surface triangle's plane, metres /
// sigma_m (its robust cut-off is the residual block's Tukey loss).
struct TipContactResidual {
  const HandMeshModel* model = nullptr;
  HandPoseSpace space;
  const std::vector<TipContact>* contacts = nullptr;
  double sigma_m = 0.001;

  template <typename T>
  bool operator()(const T* rotation, const T* pose, const T* shape, const T* translation,
                  T* residuals) const {
    const auto full = FullHandPose(*model, space, rotation, pose);
    const PosedHandSkeleton<T> skeleton =
        PoseHandSkeleton(*model, full.data(), shape, translation);
    for (std::size_t i = 0; i < contacts->size(); ++i) {
      const TipContact& c = (*contacts)[i];
      const Vector3T<T> v = PosedHandVertex(*model, skeleton, shape, c.hand_vertex);
      residuals[i] = c.surface_normal.cast<T>().dot(v - c.surface_point.cast<T>()) / sigma_m;
    }
    return true;
  }
};

}  // namespace hoikit
