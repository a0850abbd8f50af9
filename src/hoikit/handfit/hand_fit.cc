#include "hoikit/handfit/hand_fit.h"

#include <ceres/ceres.h>

#include "hoikit/core/check.h"
#include "hoikit/handfit/fit_problem.h"

namespace hoikit {

void HandFitOptions::Check() const {
  const int pca_components = space.pca_components;
  HOIKIT_CHECK_OPTION(HandFitOptions, pca_components,
                      pca_components >= 0 && pca_components <= kMeshHandPoseDims);
  HOIKIT_CHECK_OPTION(HandFitOptions, sigma_2d_px, sigma_2d_px > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, cauchy_2d, cauchy_2d >= 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, sigma_3d_m, sigma_3d_m > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, cauchy_3d, cauchy_3d >= 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, remask_sigmas, remask_sigmas >= 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, angle_sigma_rad, angle_sigma_rad > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, translation_step_sigma_m,
                      translation_step_sigma_m > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, pose_acceleration_sigma,
                      pose_acceleration_sigma > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, rotation_acceleration_sigma_rad,
                      rotation_acceleration_sigma_rad > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, shape_sigma, shape_sigma > 0.0);
  const bool shape_needs_joint = !estimate_shape || joint;
  HOIKIT_CHECK_OPTION(HandFitOptions, shape_needs_joint, shape_needs_joint);
  const Eigen::Index fixed_shape_size = fixed_shape.size();
  HOIKIT_CHECK_OPTION(HandFitOptions, fixed_shape_size,
                      fixed_shape_size == 0 || fixed_shape_size == kFitShape);
  HOIKIT_CHECK_OPTION(HandFitOptions, max_iterations_frame, max_iterations_frame >= 1);
  HOIKIT_CHECK_OPTION(HandFitOptions, max_iterations_joint, max_iterations_joint >= 1);
  HOIKIT_CHECK_OPTION(HandFitOptions, min_keypoints,
                      min_keypoints >= 3 && min_keypoints <= kNumHandKeypoints);
  HOIKIT_CHECK_OPTION(HandFitOptions, penetration_sigma_m, penetration_sigma_m > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, attraction_sigma_m, attraction_sigma_m > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, attraction_radius_m, attraction_radius_m >= 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, contact_search_m,
                      contact_search_m >= attraction_radius_m);
  HOIKIT_CHECK_OPTION(HandFitOptions, contact_rounds, contact_rounds >= 0);
  HOIKIT_CHECK_OPTION(HandFitOptions, tip_contact_sigma_m, tip_contact_sigma_m > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, tip_contact_radius_m, tip_contact_radius_m > 0.0);
  HOIKIT_CHECK_OPTION(HandFitOptions, threads, threads >= 1);
}

PosedHandMesh PoseFittedHand(const HandMeshModel& model, const HandPoseSpace& space,
                             const Eigen::VectorXd& shape, const FittedHandFrame& frame) {
  HandMeshParameters p;
  p.global_rotation = frame.global_rotation;
  p.hand_pose = frame.hand_pose;
  p.shape = shape;
  p.translation = frame.translation;
  return PoseHandMesh(model, space, p);
}

namespace {

bool IsFitted(const FitState& s, int i) {
  return i >= 0 && i < static_cast<int>(s.fitted.size()) && s.fitted[i];
}

}  // namespace

int SolveFrames(FitState& s, const std::vector<int>& free_frames, bool shape_free,
                int max_iterations, const std::vector<FrameBlocks>& starts) {
  const HandFitOptions& o = *s.options;
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  // PCA: the pose block holds 45 values, of which the first pca_components are used.
  std::unique_ptr<ceres::SubsetManifold> pca_manifold;
  if (o.space.pca_components > 0 && o.space.pca_components < kMeshHandPoseDims) {
    std::vector<int> constant;
    for (int i = o.space.pca_components; i < kMeshHandPoseDims; ++i)
      constant.push_back(i);
    pca_manifold = std::make_unique<ceres::SubsetManifold>(kMeshHandPoseDims, constant);
  }
  std::vector<bool> is_free(s.blocks.size(), false);
  for (const int i : free_frames) is_free[i] = true;
  const auto add_blocks = [&](int i) {
    FrameBlocks& b = s.blocks[i];
    if (problem.HasParameterBlock(RotationBlock(b))) return;
    problem.AddParameterBlock(RotationBlock(b), 3);
    problem.AddParameterBlock(PoseBlock(b), kMeshHandPoseDims);
    problem.AddParameterBlock(TranslationBlock(b), 3);
    if (pca_manifold) problem.SetManifold(PoseBlock(b), pca_manifold.get());
    if (!is_free[i]) {
      problem.SetParameterBlockConstant(RotationBlock(b));
      problem.SetParameterBlockConstant(PoseBlock(b));
      problem.SetParameterBlockConstant(TranslationBlock(b));
    }
  };
  problem.AddParameterBlock(s.shape.data(), kFitShape);
  if (!shape_free) problem.SetParameterBlockConstant(s.shape.data());

  for (const int i : free_frames) {
    FrameBlocks& b = s.blocks[i];
    add_blocks(i);
    HandKeypointTerms keypoints;
    keypoints.model = s.model;
    keypoints.space = o.space;
    keypoints.cameras = s.cameras;
    keypoints.frame = &(*s.frames)[i];
    keypoints.sigma_px = o.sigma_2d_px;
    // Within the model's mask (step 3) the outliers are gone: squared loss, the
    // efficient one for Gaussian inliers.
    keypoints.cauchy_2d = s.remasked ? 0.0 : o.cauchy_2d;
    keypoints.sigma_3d_m = o.sigma_3d_m;
    keypoints.cauchy_3d = s.remasked ? 0.0 : o.cauchy_3d;
    keypoints.use_2d = o.use_2d ? &s.use_2d[i] : nullptr;
    keypoints.use_3d = o.use_3d ? &s.use_3d[i] : nullptr;
    auto keypoint_cost = std::make_unique<HandKeypointCost>(keypoints);
    if (keypoint_cost->num_residuals() > 0) {
      problem.AddResidualBlock(keypoint_cost.release(), nullptr, RotationBlock(b),
                               PoseBlock(b), s.shape.data(), TranslationBlock(b));
    }
    if (o.use_angle_limits) {
      auto* angle = new AngleLimitResidual;
      angle->model = s.model;
      angle->space = o.space;
      angle->limits = &s.limits;
      angle->sigma_rad = o.angle_sigma_rad;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<AngleLimitResidual, kMeshHandPoseDims,
                                          kMeshHandPoseDims>(angle),
          nullptr, PoseBlock(b));
    }
    if (!s.pairs.empty() && !s.pairs[i].empty()) {
      auto* contact = new ContactResidual;
      contact->model = s.model;
      contact->space = o.space;
      contact->pairs = &s.pairs[i];
      contact->penetration_sigma_m = o.penetration_sigma_m;
      contact->attraction_sigma_m = o.attraction_sigma_m;
      contact->use_penetration = o.use_penetration;
      contact->use_attraction = o.use_attraction;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ContactResidual, ceres::DYNAMIC, 3,
                                          kMeshHandPoseDims, kFitShape, 3>(
              contact, contact->NumResiduals()),
          nullptr, RotationBlock(b), PoseBlock(b), s.shape.data(), TranslationBlock(b));
    }
    if (o.use_tip_contact && !s.tips.empty() && !s.tips[i].empty()) {
      auto* tip = new TipContactResidual;
      tip->model = s.model;
      tip->space = o.space;
      tip->contacts = &s.tips[i];
      tip->sigma_m = o.tip_contact_sigma_m;
      // Tukey's biweight: the pull fades to zero at the radius, so a tip that is not in
      // contact (or leaves the band while solving) is not pulled.
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<TipContactResidual, ceres::DYNAMIC, 3,
                                          kMeshHandPoseDims, kFitShape, 3>(
              tip, static_cast<int>(s.tips[i].size())),
          new ceres::TukeyLoss(o.tip_contact_radius_m / o.tip_contact_sigma_m),
          RotationBlock(b), PoseBlock(b), s.shape.data(), TranslationBlock(b));
    }
  }
  if (o.use_temporal) {
    // Every step (i-1, i) and acceleration (i-2, i-1, i) touching a free frame.
    std::vector<int> ends;
    for (const int i : free_frames)
      for (int k = i; k <= i + 2; ++k) ends.push_back(k);
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    const int pose_size = o.space.hand_pose_size();
    for (const int i : ends) {
      if (!IsFitted(s, i) || !IsFitted(s, i - 1)) continue;
      if (is_free[i] || is_free[i - 1]) {
        add_blocks(i);
        add_blocks(i - 1);
        auto* step = new TranslationStepResidual{o.translation_step_sigma_m};
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<TranslationStepResidual, 3, 3, 3>(step),
            nullptr, TranslationBlock(s.blocks[i - 1]), TranslationBlock(s.blocks[i]));
      }
      if (!IsFitted(s, i - 2) || !(is_free[i] || is_free[i - 1] || is_free[i - 2])) {
        continue;
      }
      add_blocks(i - 2);
      FrameBlocks &a = s.blocks[i - 2], &b = s.blocks[i - 1], &c = s.blocks[i];
      auto* pose = new PoseAccelerationResidual{pose_size, o.pose_acceleration_sigma};
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<PoseAccelerationResidual, ceres::DYNAMIC,
                                          kMeshHandPoseDims, kMeshHandPoseDims,
                                          kMeshHandPoseDims>(pose, pose_size),
          nullptr, PoseBlock(a), PoseBlock(b), PoseBlock(c));
      auto* turn = new RotationAccelerationResidual{o.rotation_acceleration_sigma_rad};
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<RotationAccelerationResidual, 3, 3, 3, 3>(turn),
          nullptr, RotationBlock(a), RotationBlock(b), RotationBlock(c));
    }
  }
  if (shape_free) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ShapePriorResidual, kFitShape, kFitShape>(
            new ShapePriorResidual{o.shape_sigma}),
        nullptr, s.shape.data());
  }

  if (free_frames.size() == 1 && !starts.empty()) {
    FrameBlocks& b = s.blocks[free_frames[0]];
    FrameBlocks best = b;
    double best_cost = 0.0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &best_cost, nullptr, nullptr,
                     nullptr);
    for (const FrameBlocks& start : starts) {
      b = start;
      double cost = 0.0;
      problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr,
                       nullptr);
      if (cost < best_cost) {
        best_cost = cost;
        best = start;
      }
    }
    b = best;
  }
  ceres::Solver::Options solver;
  if (free_frames.size() <= 1) {
    solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  } else {
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
      solver.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
    }
  }
  solver.max_num_iterations = max_iterations;
  // The joint pass's shape is weakly seen by keypoints (a flat valley): Ceres' default
  // 1e-6 stops early there. Measured on the default ring session (300 frames): MPVPE
  // 1.065 mm at 1e-6, 1.027 mm at 1e-7, 1.019 mm at 1e-8 (for 1.6x more time).
  if (free_frames.size() > 1) solver.function_tolerance = 1e-7;
  solver.num_threads = o.threads;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  return static_cast<int>(summary.iterations.size());
}

}  // namespace hoikit
