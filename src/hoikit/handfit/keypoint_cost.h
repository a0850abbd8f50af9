// Eq. 6 and 7 of the hand fit (hand_fit.h) for one frame, as a ceres::CostFunction with
// closed-form Jacobians: the 21 keypoints and their derivatives come from
// hand/keypoint_jacobian.h, the projections' and the Cauchy losses' derivatives are
// written out here, so no Ceres Jet is needed. Parameter blocks: global rotation (3,
// angle-axis, radians), hand pose (45: axis-angles, or PCA coefficients in the first
// entries), shape (kFitShape betas), translation (3, metres).
//
// Residuals, in units of their noise: per used 2D keypoint (pixels / sigma_px, weighted
// by the square root of its score) and per used triangulated keypoint (metres /
// sigma_3d_m). Robust loss: Ceres applies a loss to a whole residual block, and the
// terms of a frame are one block (the model is evaluated once per frame), so the Cauchy
// loss is applied per observation inside: a residual r with s = |r|^2 becomes
// r sqrt(rho(s) / s), rho(s) = c^2 log(1 + s / c^2), whose square is exactly rho(s) (the
// cost and its gradient are those of the robust loss; only the Gauss-Newton Hessian
// differs from Ceres' corrected one). A point behind a camera gets the residual of a
// point at 1 mm depth.
//
// Why not autodiff: with ceres::Jet<double, 61> a frame's evaluation with Jacobians took
// about 1 ms (12 views), the keypoints alone 460 us; in closed form about 30 us
// (bench/hand_fit_bench.cc, BM_KeypointCost). A test checks the Jacobians against
// central differences.
#pragma once

#include <ceres/cost_function.h>

#include <array>
#include <vector>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/handfit/hand_fit_input.h"

namespace hoikit {

inline constexpr int kFitShape = 10;  // MANO's betas; the fit requires this many

struct HandKeypointTerms {
  const HandMeshModel* model = nullptr;
  HandPoseSpace space;
  const std::vector<FitCamera>* cameras = nullptr;
  const HandFitFrame* frame = nullptr;
  const std::vector<char>* use_2d = nullptr;  // per observation of the frame; null: none
  const std::array<char, kNumHandKeypoints>* use_3d = nullptr;  // null: none
  double sigma_px = 2.0, cauchy_2d = 3.0;  // cauchy_* in sigmas; 0 = squared loss
  double sigma_3d_m = 0.005, cauchy_3d = 3.0;

  int NumResiduals() const;
};

class HandKeypointCost final : public ceres::CostFunction {
 public:
  // The pointers of `terms` must outlive the cost.
  explicit HandKeypointCost(const HandKeypointTerms& terms);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  HandKeypointTerms terms_;
};

}  // namespace hoikit
