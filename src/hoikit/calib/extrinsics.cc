#include "hoikit/calib/extrinsics.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hoikit/geometry/pose_block.h"
#include "hoikit/calib/adjustment_options.h"
#include "hoikit/calib/reprojection_cost.h"
#include "hoikit/core/check.h"
#include "hoikit/core/parallel.h"

namespace hoikit {
namespace {

// One marker id's corner errors in one camera, as they are summed.
struct MarkerTally {
  int observations = 0, rejected = 0;
  double sum_sq = 0.0, max_px = 0.0;
  MarkerResiduals Residuals(int id) const {
    return {id, observations, rejected,
            observations > 0 ? std::sqrt(sum_sq / (4.0 * observations)) : 0.0, max_px};
  }
};

// One camera's matched observations and its state during the refinement.
struct CameraState {
  std::vector<MarkerCorrespondence> markers;
  std::vector<bool> used;
  std::vector<double> params;  // intrinsics, held constant
  PoseBlock pose;
};

void Match(const CameraMarkerViews& views, const MarkerMap& box, CameraState* state,
           CameraExtrinsics* result) {
  std::set<int> unknown;
  result->images = static_cast<int>(views.images.size());
  for (const std::vector<MarkerDetection>& image : views.images) {
    bool any_known = false;
    for (const MarkerDetection& detection : image) {
      ++result->num_detections;
      const Marker* marker = box.Find(detection.id);
      if (marker == nullptr) {
        ++result->unknown_id_detections;
        unknown.insert(detection.id);
        continue;
      }
      any_known = true;
      MarkerCorrespondence& c = state->markers.emplace_back();
      c.id = detection.id;
      c.corners_in_world = marker->corners_in_body;
      c.corners_px = detection.corners_px;
    }
    result->images_with_markers += any_known;
  }
  result->unknown_ids.assign(unknown.begin(), unknown.end());
}

ceres::Solver::Summary RefineJointly(const std::vector<CameraMarkerViews>& cameras,
                                     const std::vector<CameraExtrinsics>& results,
                                     const ExtrinsicsOptions& options,
                                     std::vector<CameraState>* states) {
  ceres::Problem problem(CallerOwnedProblemOptions());
  ceres::HuberLoss loss(options.huber_px);
  ceres::EigenQuaternionManifold manifold;
  for (std::size_t i = 0; i < states->size(); ++i) {
    if (!results[i].ok) continue;
    CameraState& state = (*states)[i];
    for (std::size_t m = 0; m < state.markers.size(); ++m) {
      if (!state.used[m]) continue;
      for (int k = 0; k < 4; ++k) {
        problem.AddResidualBlock(
            CreateReprojectionCost(cameras[i].camera.model,
                                   state.markers[m].corners_px[k],
                                   state.markers[m].corners_in_world[k]),
            &loss, state.params.data(), state.pose.q, state.pose.t);
      }
    }
    problem.SetParameterBlockConstant(state.params.data());
    problem.SetManifold(state.pose.q, &manifold);
  }
  const ceres::Solver::Options solver_options = AdjustmentSolverOptions(
      ceres::DENSE_SCHUR, options.max_iterations, options.num_threads);
  ceres::Solver::Summary summary;
  if (problem.NumResidualBlocks() > 0) ceres::Solve(solver_options, &problem, &summary);
  return summary;
}

}  // namespace

void ExtrinsicsOptions::Check() const {
  pnp.Check();
  HOIKIT_CHECK_OPTION(ExtrinsicsOptions, huber_px, huber_px > 0.0);
  HOIKIT_CHECK_OPTION(ExtrinsicsOptions, outlier_px, outlier_px > 0.0);
  HOIKIT_CHECK_OPTION(ExtrinsicsOptions, min_markers, min_markers >= 1);
  HOIKIT_CHECK_OPTION(ExtrinsicsOptions, max_iterations, max_iterations > 0);
  HOIKIT_CHECK_OPTION(ExtrinsicsOptions, num_threads, num_threads >= 1);
}

ExtrinsicsSummary LocateCameras(const std::vector<CameraMarkerViews>& cameras,
                                const MarkerMap& box, const ExtrinsicsOptions& options) {
  options.Check();
  ExtrinsicsSummary summary;
  summary.cameras.resize(cameras.size());
  std::vector<CameraState> states(cameras.size());
  ParallelFor(0, cameras.size(), [&](std::size_t i) {
    CameraExtrinsics& result = summary.cameras[i];
    CameraState& state = states[i];
    result.name = cameras[i].name;
    state.params = cameras[i].camera.params;
    Match(cameras[i], box, &state, &result);
    if (state.markers.empty()) {
      result.failure = "no marker of the box map was detected in " +
                       std::to_string(result.images) + " images";
      return;
    }
    const MarkerPnpResult pnp =
        EstimatePoseFromMarkers(cameras[i].camera, state.markers, options.pnp);
    if (!pnp.ok || pnp.num_inliers < options.min_markers) {
      result.failure = "only " + std::to_string(pnp.num_inliers) +
                       " marker observations agree on a pose (at least " +
                       std::to_string(options.min_markers) + " needed)";
      return;
    }
    result.ok = true;
    result.pnp_rms_px = pnp.rms_px;
    state.used = pnp.inlier;
    state.pose = PoseBlock(pnp.cam_from_world);
  });

  for (int round = 0; round < 2; ++round) {
    const ceres::Solver::Summary solve =
        RefineJointly(cameras, summary.cameras, options, &states);
    summary.iterations += static_cast<int>(solve.iterations.size());
    summary.converged = solve.termination_type == ceres::CONVERGENCE;
    int dropped = 0;
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      if (!summary.cameras[i].ok) continue;
      CameraState& state = states[i];
      const Rigid3d pose = state.pose.ToRigid3d();
      for (std::size_t m = 0; m < state.markers.size(); ++m) {
        if (state.used[m] &&
            MarkerRmsPx(cameras[i].camera, pose, state.markers[m]) > options.outlier_px) {
          state.used[m] = false;
          ++dropped;
        }
      }
    }
    if (dropped == 0) break;
  }

  for (std::size_t i = 0; i < cameras.size(); ++i) {
    CameraExtrinsics& result = summary.cameras[i];
    if (!result.ok) continue;
    const CameraState& state = states[i];
    result.cam_from_box = state.pose.ToRigid3d();
    std::vector<double> errors;
    std::map<int, MarkerTally> by_id;
    for (std::size_t m = 0; m < state.markers.size(); ++m) {
      MarkerTally& tally = by_id[state.markers[m].id];
      if (!state.used[m]) {
        ++result.outlier_detections;
        ++tally.rejected;
        continue;
      }
      ++result.num_markers;
      ++tally.observations;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d x_in_cam =
            result.cam_from_box * state.markers[m].corners_in_world[k];
        const double e =
            (cameras[i].camera.ImgFromCam(x_in_cam) - state.markers[m].corners_px[k])
                .norm();
        errors.push_back(e);
        tally.sum_sq += e * e;
        tally.max_px = std::max(tally.max_px, e);
      }
    }
    for (const auto& [id, tally] : by_id) {
      result.num_distinct_markers += tally.observations > 0;
      result.markers.push_back(tally.Residuals(id));
    }
    if (result.num_markers < options.min_markers) {
      result.ok = false;
      result.failure = "only " + std::to_string(result.num_markers) +
                       " marker observations left after outlier rejection";
    }
    result.stats = ComputeErrorStats(std::move(errors));
  }
  return summary;
}

}  // namespace hoikit
