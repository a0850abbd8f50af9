// The Ceres settings the calibration adjustments share (intrinsics, extrinsics, the
// board rig): problems that do not own their loss and manifolds (the adjustments keep
// those on the stack), and tight tolerances, so the solution does not depend on where
// the solver stopped.
#pragma once

#include <ceres/problem.h>
#include <ceres/solver.h>

namespace hoikit {

inline ceres::Problem::Options CallerOwnedProblemOptions() {
  ceres::Problem::Options options;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

// Function and parameter tolerances 1e-12.
inline ceres::Solver::Options AdjustmentSolverOptions(ceres::LinearSolverType linear_solver,
                                                      int max_iterations, int num_threads) {
  ceres::Solver::Options options;
  options.linear_solver_type = linear_solver;
  options.max_num_iterations = max_iterations;
  options.num_threads = num_threads;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  return options;
}

}  // namespace hoikit
