// Eq. 6 and 7 of the hand fit (hand_fit.h) for one frame, as a ceres::CostFunction with
// closed-form Jacobians: the 21 keypoints and their derivatives come from
// hand/keypoint_jacobian.h, the projections' and the Cauchy losses' derivatives are
// written out here, so no Ceres Jet is needed. Parameter blocks: global rotation (3,
// angle-axis, radians), hand pose (45: axis-angles, or PCA coefficients in the first
// entries), shape (kFitShape betas), translation (3, metres).
//
// The residuals, in units of their noise: per used 2D keypoint (pixels / sigma_px, weighted
// by the square root of its score) and per used triangulated keypoint (metres /
// sigma_3d_m). Robust loss: Ceres applies a loss to a whole residual block, and the
// terms of a frame are one block (the model is evaluated once per frame), so the Cauchy
// loss is applied per observation inside: a residual r with s = |r|^2 becomes
// r sqrt(rho(s) / s), rho(s) = c^2 log(1 + s / c^2), whose square is exactly rho(s) (the
// cost and its gradient are those of the robust loss; only the Gauss-Newton Hessian
// differs from Ceres' corrected one). A point behind a camera gets the residual of a
// point at 1 mm depth.
//
// Compressed residuals: a frame has up to 12 x 21 x 2 + 63 of them, but they depend on
// the parameters only through the 21 keypoints. Per keypoint k with the cost c_k =
// sum |r|^2 of its residuals, their gradient g_k = sum J_r^T r and Gauss-Newton matrix
// H_k = sum J_r^T J_r (J_r: by the keypoint, 3 columns), the cost returns four
// residuals r~ = (L^-1 g_k, sqrt(c_k - |L^-1 g_k|^2)) with the Jacobian rows (L^T G_k;
// 0), L L^T = H_k (G_k: the keypoint's Jacobian by the parameters). Their cost, gradient
// and Gauss-Newton matrix are exactly those of the full residuals, so every Levenberg-
// Marquardt step is the same, while the solver's normal equations have at most 84 rows
// instead of 567 (the dense Cholesky's J^T J was most of a frame's time). Without
// Jacobians the cost returns (0, 0, 0, sqrt(c_k)), the same cost.
//
// Why not autodiff: with ceres::Jet<double, 61> the keypoints alone take 420 us
// (bench/hand_mesh_bench.cc, BM_KeypointsJet), and every projection and loss ran on
// Jets too; in closed form a frame of 12 views (252 observations) costs 36.5 us with
// Jacobians, 11.7 us without (bench/hand_fit_bench.cc, BM_KeypointCost; median CPU time
// on a shared machine). A test checks the Jacobians against
// central differences and the compressed cost, gradient and Gauss-Newton matrix
// against the full residuals.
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
};

class HandKeypointCost final : public ceres::CostFunction {
 public:
  // The pointers of `terms` must outlive the cost.
  explicit HandKeypointCost(const HandKeypointTerms& terms);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  HandKeypointTerms terms_;
  std::vector<int> keypoints_;  // the keypoints with residuals, ascending
};

}  // namespace hoikit
