// The residuals of the multi-view hand fit (hand_fit.h), as Ceres functors over the
// parameter blocks of one frame: global rotation (3, angle-axis, radians), hand pose
// (45: axis-angles, or PCA coefficients in the first entries), shape (kFitShape betas)
// and translation (3, metres). Each term is divided by its standard deviation, so the
// squared residuals are the seed's losses (C.3, Eq. 6-11) in units of their noise.
//
// Robust loss: Ceres applies a loss to a whole residual block, and the 2D and 3D
// terms of a frame are one block (the model is evaluated once per frame), so the
// Cauchy loss is applied per observation inside the functor: a residual r with
// s = |r|^2 becomes r sqrt(rho(s) / s), rho(s) = c^2 log(1 + s / c^2), whose square is
// exactly rho(s) (the cost and its gradient are those of the robust loss; only the
// Gauss-Newton Hessian differs from Ceres' corrected one).
#pragma once

#include <ceres/rotation.h>

#include <array>
#include <cmath>
#include <vector>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/handfit/angle_limits.h"
#include "hoikit/handfit/contact.h"
#include "hoikit/handfit/hand_fit_input.h"

namespace hoikit {

inline constexpr int kFitShape = 10;  // MANO's betas; the fit requires this many

// Scales the 2-vector or 3-vector residual r in place so that |r|^2 = rho(|r|^2).
template <typename T, int N>
void CauchyInPlace(double scale, T* r) {
  if (scale <= 0.0) return;
  T s = T(0.0);
  for (int i = 0; i < N; ++i) s += r[i] * r[i];
  if (s < T(1e-12)) return;
  const double c2 = scale * scale;
  const T factor = sqrt(T(c2) * log(T(1.0) + s / T(c2)) / s);
  for (int i = 0; i < N; ++i) r[i] *= factor;
}

// Eq. 6 and 7 for one frame: every 2D keypoint of use_2d (pixels / sigma_px, weighted
// by the square root of its score) and every triangulated 3D keypoint of use_3d
// (metres / sigma_3d_m).
struct KeypointResidual {
  const HandMeshModel* model = nullptr;
  HandPoseSpace space;
  const std::vector<FitCamera>* cameras = nullptr;
  const HandFitFrame* frame = nullptr;
  const std::vector<char>* use_2d = nullptr;  // per observation of the frame
  const std::array<char, kNumHandKeypoints>* use_3d = nullptr;
  double sigma_px = 2.0, cauchy_2d = 3.0;  // cauchy_* in sigmas; 0 = squared loss
  double sigma_3d_m = 0.005, cauchy_3d = 3.0;

  int NumResiduals() const {
    int n = 0;
    if (use_2d)
      for (const char used : *use_2d) n += used ? 2 : 0;
    if (use_3d)
      for (const char used : *use_3d) n += used ? 3 : 0;
    return n;
  }

  template <typename T>
  bool operator()(const T* rotation, const T* pose, const T* shape, const T* translation,
                  T* residuals) const {
    const auto full = FullHandPose(*model, space, rotation, pose);
    const PosedHandSkeleton<T> skeleton =
        PoseHandSkeleton(*model, full.data(), shape, translation);
    const auto keypoints = PosedHandKeypoints(*model, skeleton, shape);
    T* r = residuals;
    if (use_2d) {
      for (std::size_t j = 0; j < frame->observations.size(); ++j) {
        if (!(*use_2d)[j]) continue;
        const FitObservation& o = frame->observations[j];
        const FitCamera& c = (*cameras)[o.camera];
        const Vector3T<T> x =
            c.rotation.cast<T>() * keypoints[o.keypoint] + c.translation.cast<T>();
        const double w = std::sqrt(o.score) / sigma_px;
        // A point behind the camera: the residual of a point at 1 mm depth.
        const T z = x.z() > T(1e-3) ? x.z() : T(1e-3);
        r[0] = w * c.fx * (x.x() / z - o.normalised.x());
        r[1] = w * c.fy * (x.y() / z - o.normalised.y());
        CauchyInPlace<T, 2>(cauchy_2d, r);
        r += 2;
      }
    }
    if (use_3d) {
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        if (!(*use_3d)[k]) continue;
        const Vector3T<T> d = keypoints[k] - frame->keypoints3d[k]->cast<T>();
        for (int i = 0; i < 3; ++i) r[i] = d(i) / sigma_3d_m;
        CauchyInPlace<T, 3>(cauchy_3d, r);
        r += 3;
      }
    }
    return true;
  }
};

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

}  // namespace hoikit
