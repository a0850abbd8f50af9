#include "hoikit/calib/board_rig_adjustment.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "hoikit/calib/adjustment_options.h"
#include "hoikit/calib/reprojection_cost.h"
#include "hoikit/core/error.h"
#include "hoikit/geometry/pose_block.h"

namespace hoikit {
namespace {

// Per camera: moment name -> index of the used view.
using ViewIndex = std::map<std::string, std::size_t>;

// Distance used to compare pose estimates: 1 per degree plus 1 per centimetre.
double PoseDistance(const Rigid3d& a, const Rigid3d& b) {
  return RotationDistance(a, b) * 180.0 / M_PI + TranslationDistance(a, b) * 100.0;
}

// The estimate with the most others within 1 unit (1 deg + 1 cm), ties broken by the
// summed capped distance: robust to a few wrong moments.
Rigid3d Medoid(const std::vector<Rigid3d>& candidates) {
  std::size_t best = 0;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    double score = 0.0;
    for (const Rigid3d& other : candidates)
      score += std::min(PoseDistance(candidates[i], other), 1.0);
    if (score < best_score) {
      best_score = score;
      best = i;
    }
  }
  return candidates[best];
}

}  // namespace

RigAdjustment AdjustBoardRig(const std::vector<BoardRigCamera>& cameras,
                             const CalibrationBoard& board,
                             const BoardRigOptions& options,
                             const std::set<std::string>& left_out) {
  if (cameras.size() < 2) ThrowBadInput("a shared-board rig needs at least two cameras");
  const std::size_t n = cameras.size();
  // board_from_flipped_board: a chessboard's corner order rotated by 180 degrees maps
  // corner i to corner N-1-i, i.e. (x, y) -> (W - x, H - y). Boards whose corners carry
  // ids are never flipped.
  const bool ambiguous = board.OrderAmbiguous();
  Rigid3d flip;
  if (const Chessboard* chessboard = board.chessboard()) {
    flip = Rigid3d(Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ())),
                   Eigen::Vector3d((chessboard->cols - 1) * chessboard->square_m,
                                   (chessboard->rows - 1) * chessboard->square_m, 0.0));
  }
  std::vector<ViewIndex> index(n);
  for (std::size_t c = 0; c < n; ++c) {
    const auto& views = cameras[c].intrinsics.views;
    for (std::size_t v = 0; v < views.size() && v < cameras[c].views.size(); ++v) {
      const bool whole = static_cast<int>(cameras[c].views[v].pixels.size()) ==
                         board.NumCorners();
      if (views[v].used && (whole || !ambiguous) &&
          !left_out.count(cameras[c].views[v].name)) {
        index[c][cameras[c].views[v].name] = v;
      }
    }
  }
  auto pose_of = [&](std::size_t c, std::size_t v) {
    return cameras[c].intrinsics.views[v].cam_from_board;
  };

  // Placement by breadth-first growth from the reference camera.
  std::vector<std::optional<Rigid3d>> cam_from_ref(n);
  std::vector<std::map<std::string, bool>> flipped(n);  // per camera and moment
  cam_from_ref[0] = Rigid3d();
  for (const auto& [moment, v] : index[0]) flipped[0][moment] = false;
  auto assign_flips = [&](std::size_t b) {
    for (const auto& [moment, v] : index[b]) {
      bool flip_b = false;
      for (std::size_t p = 0; p < n; ++p) {
        if (p == b || !cam_from_ref[p] || !flipped[p].count(moment)) continue;
        const Rigid3d board_pose = cam_from_ref[p]->Inverse() *
                                   pose_of(p, index[p].at(moment)) *
                                   (flipped[p].at(moment) ? flip : Rigid3d());
        const Rigid3d predicted = *cam_from_ref[b] * board_pose;
        const Rigid3d plain = pose_of(b, v);
        flip_b = ambiguous &&
                 PoseDistance(plain * flip, predicted) < PoseDistance(plain, predicted);
        break;
      }
      flipped[b][moment] = flip_b;
    }
  };
  for (;;) {
    std::size_t best_a = 0, best_b = 0;
    int best_shared = 0;
    for (std::size_t a = 0; a < n; ++a) {
      if (!cam_from_ref[a]) continue;
      for (std::size_t b = 0; b < n; ++b) {
        if (cam_from_ref[b]) continue;
        int shared = 0;
        for (const auto& [moment, v] : index[b]) shared += index[a].count(moment);
        if (shared > best_shared) {
          best_shared = shared;
          best_a = a;
          best_b = b;
        }
      }
    }
    if (best_shared == 0) break;
    std::vector<Rigid3d> candidates;
    for (const auto& [moment, vb] : index[best_b]) {
      const auto it = index[best_a].find(moment);
      if (it == index[best_a].end()) continue;
      const Rigid3d a_from_board =
          pose_of(best_a, it->second) * (flipped[best_a].at(moment) ? flip : Rigid3d());
      candidates.push_back(pose_of(best_b, vb) * a_from_board.Inverse());
      if (ambiguous) candidates.push_back(pose_of(best_b, vb) * flip * a_from_board.Inverse());
    }
    cam_from_ref[best_b] = Medoid(candidates) * *cam_from_ref[best_a];
    assign_flips(best_b);
  }
  if (std::none_of(cam_from_ref.begin() + 1, cam_from_ref.end(),
                   [](const auto& p) { return p.has_value(); })) {
    ThrowBadInput("camera " + cameras[0].name +
                      " shares no board view (same image name) with any other camera",
                  {}, "capture the board with several cameras at the same moments");
  }

  // Board poses in the reference frame, from the first placed camera seeing each.
  std::map<std::string, PoseBlock> boards;
  for (std::size_t c = 0; c < n; ++c) {
    if (!cam_from_ref[c]) continue;
    for (const auto& [moment, v] : index[c]) {
      if (boards.count(moment)) continue;
      boards[moment] = PoseBlock(cam_from_ref[c]->Inverse() * pose_of(c, v) *
                                 (flipped[c].at(moment) ? flip : Rigid3d()));
    }
  }

  std::vector<PoseBlock> extrinsics(n);
  std::vector<std::vector<double>> params(n);
  for (std::size_t c = 0; c < n; ++c) {
    params[c] = cameras[c].intrinsics.camera.params;
    if (cam_from_ref[c]) extrinsics[c] = PoseBlock(*cam_from_ref[c]);
  }
  ceres::Problem problem(CallerOwnedProblemOptions());
  ceres::HuberLoss loss(options.huber_px);
  ceres::EigenQuaternionManifold manifold;
  // Corner i of camera c's view of `moment` in the board frame of the moment's pose.
  auto point_of = [&](std::size_t c, const std::string& moment, std::size_t i) {
    const Eigen::Vector3d& p = cameras[c].views[index[c].at(moment)].points_in_board[i];
    return flipped[c].at(moment) ? Eigen::Vector3d(flip * p) : p;
  };
  for (std::size_t c = 0; c < n; ++c) {
    if (!cam_from_ref[c]) continue;
    const CameraModel model = cameras[c].intrinsics.camera.model;
    for (const auto& [moment, v] : index[c]) {
      PoseBlock& pose = boards.at(moment);
      const BoardView& view = cameras[c].views[v];
      for (std::size_t i = 0; i < view.pixels.size(); ++i) {
        if (c == 0) {
          problem.AddResidualBlock(
              CreateReprojectionCost(model, view.pixels[i], point_of(c, moment, i)),
              &loss, params[c].data(), pose.q, pose.t);
        } else {
          problem.AddResidualBlock(CreateChainedReprojectionCost(model, view.pixels[i],
                                                                 point_of(c, moment, i)),
                                   &loss, params[c].data(), extrinsics[c].q,
                                   extrinsics[c].t, pose.q, pose.t);
        }
      }
      problem.SetManifold(pose.q, &manifold);
    }
    if (c > 0) problem.SetManifold(extrinsics[c].q, &manifold);
    if (!options.refine_intrinsics) problem.SetParameterBlockConstant(params[c].data());
  }
  const ceres::Solver::Options solver_options = AdjustmentSolverOptions(
      ceres::SPARSE_SCHUR, options.max_iterations, options.num_threads);
  ceres::Solver::Summary solve;
  ceres::Solve(solver_options, &problem, &solve);

  RigAdjustment adjustment;
  BoardRigSummary& summary = adjustment.summary;
  summary.converged = solve.termination_type == ceres::CONVERGENCE;
  summary.num_moments = static_cast<int>(boards.size());
  std::vector<double> all_errors;
  for (std::size_t c = 0; c < n; ++c) {
    BoardRigCameraResult& result = summary.cameras.emplace_back();
    result.name = cameras[c].name;
    result.camera = cameras[c].intrinsics.camera;
    result.connected = cam_from_ref[c].has_value();
    if (!result.connected) {
      summary.unconnected.push_back(result.name);
      continue;
    }
    result.camera.params = params[c];
    result.cam_from_ref = c == 0 ? Rigid3d() : extrinsics[c].ToRigid3d();
    result.baseline_m = result.cam_from_ref.Inverse().translation.norm();
    std::vector<double> errors;
    for (const auto& [moment, v] : index[c]) {
      const Rigid3d cam_from_board = result.cam_from_ref * boards.at(moment).ToRigid3d();
      double sum_sq = 0.0;
      const std::size_t num_corners = cameras[c].views[v].pixels.size();
      for (std::size_t i = 0; i < num_corners; ++i) {
        const Eigen::Vector3d x = cam_from_board * point_of(c, moment, i);
        const double e =
            (result.camera.ImgFromCam(x) - cameras[c].views[v].pixels[i]).norm();
        errors.push_back(e);
        sum_sq += e * e;
      }
      // In the camera's own corner order, as its calibration alone gives it.
      result.views[moment] = {
          std::sqrt(sum_sq / num_corners),
          cam_from_board * (flipped[c].at(moment) ? flip : Rigid3d())};
    }
    all_errors.insert(all_errors.end(), errors.begin(), errors.end());
    result.stats = ComputeErrorStats(std::move(errors));
  }
  summary.stats = ComputeErrorStats(std::move(all_errors));

  // The shared moments' views, each against the moment's anchor camera.
  auto own_pose = [&](std::size_t c, const std::string& moment) {
    return pose_of(c, index[c].at(moment)) * (flipped[c].at(moment) ? flip : Rigid3d());
  };
  for (std::size_t c = 0; c < n; ++c) {
    if (!cam_from_ref[c]) continue;
    for (const auto& [moment, v] : index[c]) {
      std::vector<std::size_t> seeing;
      for (std::size_t p = 0; p < n; ++p) {
        if (cam_from_ref[p] && index[p].count(moment)) seeing.push_back(p);
      }
      if (seeing.size() < 2) continue;
      summary.cameras[c].shared_views += 1;
      RigViewFit& fit = adjustment.views.emplace_back();
      fit.camera = c;
      fit.moment = moment;
      fit.rms_px = summary.cameras[c].views.at(moment).rms_px;
      fit.anchor = seeing.front();
      if (fit.anchor == c) continue;
      const Rigid3d implied =
          own_pose(c, moment) * own_pose(fit.anchor, moment).Inverse();
      const Rigid3d rig = summary.cameras[c].cam_from_ref *
                          summary.cameras[fit.anchor].cam_from_ref.Inverse();
      fit.rotation_rad = RotationDistance(implied, rig);
      fit.translation_m = TranslationDistance(implied, rig);
    }
  }
  return adjustment;
}

}  // namespace hoikit
