#include "hoikit/multiview/smooth_triangulation.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/median.h"
#include "hoikit/core/parallel.h"
#include "hoikit/multiview/smooth_residuals.h"

namespace hoikit {
namespace {

// One track's unknowns: a point per (frame, keypoint) that is measured or filled, and
// the edge lengths.
struct TrackProblem {
  const HandTrack* track = nullptr;
  std::vector<std::array<int, kNumHandKeypoints>> unknown;  // per frame; -1: none
  std::vector<Eigen::Vector3d> x;                           // per unknown, metres
  std::vector<int> point;                                   // per unknown: batch point
  std::vector<double> length;                               // per edge, metres
  std::vector<bool> has_length;
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
};

// Per keypoint and segment: the measured frames keep their per-frame points, runs of at
// most max_gap missing frames between two measured ones are filled by interpolation.
void ChooseUnknowns(const HandTrack& track, const BatchTriangulation& per_frame,
                    int max_gap, std::vector<SmoothOrigin>* origin, TrackProblem* out) {
  const std::vector<HandTrackFrame>& frames = track.frames;
  out->unknown.assign(frames.size(), {});
  for (auto& u : out->unknown) u.fill(-1);
  const auto add = [&](int f, int k, const Eigen::Vector3d& x, SmoothOrigin o) {
    out->unknown[f][k] = static_cast<int>(out->x.size());
    out->x.push_back(x);
    out->point.push_back(frames[f].point[k]);
    (*origin)[frames[f].point[k]] = o;
  };
  const auto measured = [&](int f, int k) {
    const int p = frames[f].point[k];
    return p >= 0 && per_frame.points[p].ok();
  };
  for (int s = 0; s < track.num_segments(); ++s) {
    const int begin = track.segment_begin[s], end = track.segment_begin[s + 1];
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      int last = -1;  // last measured frame of this keypoint in the segment
      for (int f = begin; f < end; ++f) {
        if (!measured(f, k)) continue;
        const Eigen::Vector3d& x = per_frame.points[frames[f].point[k]].point_in_rig;
        if (last >= 0 && f - last - 1 <= max_gap) {
          const Eigen::Vector3d& x0 =
              per_frame.points[frames[last].point[k]].point_in_rig;
          for (int g = last + 1; g < f; ++g) {
            if (frames[g].point[k] < 0) continue;
            const double w =
                (frames[g].t - frames[last].t) / (frames[f].t - frames[last].t);
            add(g, k, (1.0 - w) * x0 + w * x, SmoothOrigin::kFilled);
          }
        }
        add(f, k, x, SmoothOrigin::kMeasured);
        last = f;
      }
    }
  }
}

void InitialiseLengths(const std::vector<std::array<int, 2>>& edges, TrackProblem* t,
                       const std::vector<SmoothOrigin>& origin) {
  t->length.assign(edges.size(), 0.0);
  t->has_length.assign(edges.size(), false);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    std::vector<double> lengths;
    for (const auto& u : t->unknown) {
      const int a = u[edges[e][0]], b = u[edges[e][1]];
      if (a < 0 || b < 0 || origin[t->point[a]] != SmoothOrigin::kMeasured ||
          origin[t->point[b]] != SmoothOrigin::kMeasured) {
        continue;
      }
      lengths.push_back((t->x[a] - t->x[b]).norm());
    }
    if (lengths.empty()) continue;
    t->length[e] = Median(std::move(lengths));
    t->has_length[e] = t->length[e] > 0.0;
  }
}

std::unique_ptr<ceres::LossFunction> MakeLoss(const SmoothTriangulationOptions& o) {
  switch (o.loss) {
    case SmoothLoss::kHuber:
      return std::make_unique<ceres::HuberLoss>(o.loss_scale);
    case SmoothLoss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(o.loss_scale);
    case SmoothLoss::kTrivial:
    case SmoothLoss::kSoftL1PerAxis:
      break;
  }
  return nullptr;
}

// One Levenberg-Marquardt solve of a track with the current validity masks.
void Solve(const ViewSet& views, const HandBatch& hands, std::span<const double> sigma,
           const std::vector<std::uint64_t>& valid,
           const std::vector<std::array<int, 2>>& edges,
           const SmoothTriangulationOptions& options, TrackProblem* t) {
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.disable_all_safety_checks = true;  // blocks are built consistently
  ceres::Problem problem(problem_options);
  const std::unique_ptr<ceres::LossFunction> loss = MakeLoss(options);
  const double per_axis =
      options.loss == SmoothLoss::kSoftL1PerAxis ? options.loss_scale : 0.0;
  for (std::size_t u = 0; u < t->x.size(); ++u) {
    problem.AddParameterBlock(t->x[u].data(), 3);
    const int p = t->point[u];
    const std::span<const ViewObservation> observations = hands.batch.Point(p);
    for (std::size_t i = 0; i < observations.size(); ++i) {
      if (!options.all_views && !(valid[p] >> i & 1)) continue;
      const ViewObservation& o = observations[i];
      // A detection whose view has the start point behind it (only possible for a
      // gross error with all_views) would make the first evaluation fail.
      const View& view = views.views[o.view];
      if (!(view.rotation.row(2).dot(t->x[u]) + view.translation.z() > 1e-3)) continue;
      double s = sigma[o.view];
      if (options.weight_by_score) s /= std::sqrt(std::max(o.score, 1e-3));
      problem.AddResidualBlock(
          ReprojectionResidual::Create(views.views[o.view], o.pixel, s, per_axis),
          loss.get(), t->x[u].data());
    }
  }
  const HandTrack& track = *t->track;
  for (int s = 0; s < track.num_segments(); ++s) {
    const int begin = track.segment_begin[s], end = track.segment_begin[s + 1];
    for (int f = begin; f < end; ++f) {
      const double t1 = track.frames[f].t;
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        const int u1 = t->unknown[f][k];
        if (u1 < 0) continue;
        if (options.temporal_order == 1 && f > begin && t->unknown[f - 1][k] >= 0) {
          const int u0 = t->unknown[f - 1][k];
          problem.AddResidualBlock(new LinearMotionResidual<2>(track.frames[f - 1].t, t1,
                                                               options.velocity_sigma),
                                   nullptr, t->x[u0].data(), t->x[u1].data());
        }
        if (options.temporal_order == 2 && f > begin && f + 1 < end &&
            t->unknown[f - 1][k] >= 0 && t->unknown[f + 1][k] >= 0) {
          const int u0 = t->unknown[f - 1][k], u2 = t->unknown[f + 1][k];
          problem.AddResidualBlock(new LinearMotionResidual<3>(
                                       track.frames[f - 1].t, t1, track.frames[f + 1].t,
                                       options.acceleration_sigma),
                                   nullptr, t->x[u0].data(), t->x[u1].data(),
                                   t->x[u2].data());
        }
      }
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const int a = t->unknown[f][edges[e][0]], b = t->unknown[f][edges[e][1]];
        if (!t->has_length[e] || a < 0 || b < 0) continue;
        problem.AddResidualBlock(new EdgeLengthResidual(options.bone_sigma_m), nullptr,
                                 t->x[a].data(), t->x[b].data(), &t->length[e]);
      }
    }
  }
  if (problem.NumResidualBlocks() == 0) return;
  ceres::Solver::Options solver;
  if (options.linear_solver == SmoothLinearSolver::kConjugateGradients) {
    solver.linear_solver_type = ceres::CGNR;
    solver.preconditioner_type = ceres::JACOBI;  // 3x3 blocks of J^T J
  } else {
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
      solver.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
    }
  }
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  t->iterations += static_cast<int>(summary.iterations.size());
  if (t->initial_cost == 0.0) t->initial_cost = summary.initial_cost;
  t->final_cost = summary.final_cost;
}

// Every detection of each unknown within its view's radius of the smoothed point.
void Reclassify(const ViewSet& views, const HandBatch& hands,
                std::span<const double> sigma, const SmoothTriangulationOptions& options,
                const TrackProblem& t, std::vector<std::uint64_t>* valid) {
  for (std::size_t u = 0; u < t.x.size(); ++u) {
    const int p = t.point[u];
    const std::span<const ViewObservation> observations = hands.batch.Point(p);
    std::uint64_t mask = 0;
    for (std::size_t i = 0; i < observations.size(); ++i) {
      const double radius = std::max(
          options.min_radius_px, options.reclassify_sigmas * sigma[observations[i].view]);
      if (ReprojectionErrorPx(views, observations[i], t.x[u]) < radius) {
        mask |= std::uint64_t{1} << i;
      }
    }
    (*valid)[p] = mask;
  }
}

}  // namespace

std::string_view ToString(SmoothLoss loss) {
  switch (loss) {
    case SmoothLoss::kTrivial:
      return "trivial";
    case SmoothLoss::kHuber:
      return "huber";
    case SmoothLoss::kCauchy:
      return "cauchy";
    case SmoothLoss::kSoftL1PerAxis:
      return "anipose";
  }
  return "?";
}

bool ParseSmoothLoss(std::string_view name, SmoothLoss* loss) {
  for (const SmoothLoss l : {SmoothLoss::kTrivial, SmoothLoss::kHuber,
                             SmoothLoss::kCauchy, SmoothLoss::kSoftL1PerAxis}) {
    if (name == ToString(l)) {
      *loss = l;
      return true;
    }
  }
  return false;
}

void SmoothTriangulationOptions::Check() const {
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, sigma_px,
                      sigma_px >= 0.0 && std::isfinite(sigma_px));
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, default_sigma_px,
                      default_sigma_px > 0.0);
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, loss_scale,
                      loss_scale > 0.0 && std::isfinite(loss_scale));
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, temporal_order,
                      temporal_order >= 0 && temporal_order <= 2);
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, acceleration_sigma,
                      acceleration_sigma > 0.0 && std::isfinite(acceleration_sigma));
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, velocity_sigma,
                      velocity_sigma > 0.0 && std::isfinite(velocity_sigma));
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, bone_sigma_m,
                      bone_sigma_m > 0.0 && std::isfinite(bone_sigma_m));
  tracks.Check();
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, max_gap_frames, max_gap_frames >= 0);
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, reclassify_rounds,
                      reclassify_rounds >= 0);
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, reclassify_sigmas,
                      reclassify_sigmas > 0.0);
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, min_radius_px, min_radius_px >= 0.0);
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, max_iterations, max_iterations >= 1);
  HOIKIT_CHECK_OPTION(SmoothTriangulationOptions, function_tolerance,
                      function_tolerance > 0.0);
}

std::vector<std::array<int, 2>> HandLengthEdges(bool palm_edges) {
  std::vector<std::array<int, 2>> edges;
  for (int k = 1; k < kNumHandKeypoints; ++k) edges.push_back({kHandParent[k], k});
  if (palm_edges) {
    edges.push_back({kIndexMcp, kMiddleMcp});
    edges.push_back({kMiddleMcp, kRingMcp});
    edges.push_back({kRingMcp, kPinkyMcp});
  }
  return edges;
}

SmoothTriangulation SmoothTriangulate(const ViewSet& views, const HandBatch& hands,
                                      std::span<const double> row_time,
                                      const BatchTriangulation& per_frame,
                                      const SmoothTriangulationOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  const std::size_t num_points = hands.batch.num_points();
  if (per_frame.points.size() != num_points || hands.keys.size() != num_points) {
    throw Error(ErrorKind::kInternal,
                "SmoothTriangulate: " + std::to_string(per_frame.points.size()) +
                    " triangulated points and " + std::to_string(hands.keys.size()) +
                    " keys for a batch of " + std::to_string(num_points));
  }
  // The noise of each view, pixels per axis.
  std::vector<double> sigma(views.size(), options.sigma_px);
  for (int v = 0; v < views.size(); ++v) {
    if (sigma[v] > 0.0) continue;
    const std::vector<double>& estimated = per_frame.summary.noise_sigma_px;
    sigma[v] = static_cast<std::size_t>(v) < estimated.size() && estimated[v] > 0.0
                   ? estimated[v]
                   : options.default_sigma_px;
  }
  const std::vector<std::array<int, 2>> edges = options.bone_lengths
                                                    ? HandLengthEdges(options.palm_edges)
                                                    : std::vector<std::array<int, 2>>{};
  const int max_gap = options.temporal_order > 0 ? options.max_gap_frames : 0;

  SmoothTriangulation out;
  out.result = per_frame;
  out.origin.assign(num_points, SmoothOrigin::kMissing);
  std::vector<std::uint64_t> valid(num_points, 0);
  for (std::size_t p = 0; p < num_points; ++p) {
    if (per_frame.points[p].ok()) valid[p] = per_frame.points[p].valid;
    out.summary.valid_before +=
        per_frame.points[p].ok() ? per_frame.points[p].num_valid : 0;
  }
  out.tracks = MakeHandTracks(hands, row_time, options.tracks);
  std::vector<TrackProblem> problems(out.tracks.size());
  for (std::size_t i = 0; i < out.tracks.size(); ++i) {
    problems[i].track = &out.tracks[i];
    ChooseUnknowns(out.tracks[i], per_frame, max_gap, &out.origin, &problems[i]);
    InitialiseLengths(edges, &problems[i], out.origin);
  }
  ParallelFor(0, problems.size(), [&](std::size_t i) {
    TrackProblem& t = problems[i];
    for (int round = 0; round <= options.reclassify_rounds; ++round) {
      if (round > 0) Reclassify(views, hands, sigma, options, t, &valid);
      Solve(views, hands, sigma, valid, edges, options, &t);
    }
  });

  SmoothTriangulationSummary& s = out.summary;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const TrackProblem& t = problems[i];
    for (std::size_t u = 0; u < t.x.size(); ++u) {
      const int p = t.point[u];
      RobustPoint& point = out.result.points[p];
      if (!t.x[u].allFinite()) {  // not expected: keep the per-frame result
        if (!point.ok()) out.origin[p] = SmoothOrigin::kMissing;
        continue;
      }
      point.status = PointStatus::kOk;
      point.point_in_rig = t.x[u];
      point.valid = valid[p];
      point.num_valid = PopCount(valid[p]);
      double sum = 0.0;
      const std::span<const ViewObservation> observations = hands.batch.Point(p);
      for (std::size_t j = 0; j < observations.size(); ++j) {
        if (valid[p] >> j & 1) sum += ReprojectionErrorPx(views, observations[j], t.x[u]);
      }
      point.reprojection_error_px = point.num_valid > 0 ? sum / point.num_valid : 0.0;
      if (!std::isfinite(point.reprojection_error_px)) point.reprojection_error_px = 0.0;
    }
    std::vector<double> lengths(edges.size(), 0.0);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (t.has_length[e] && std::isfinite(t.length[e])) lengths[e] = t.length[e];
    }
    out.edge_length_m.push_back(std::move(lengths));
    s.hand_frames += static_cast<int>(t.track->frames.size());
    s.segments += t.track->num_segments();
    s.row_times &= t.track->row_times;
    s.iterations += t.iterations;
    s.initial_cost += t.initial_cost;
    s.final_cost += t.final_cost;
    for (const HandTrackFrame& frame : t.track->frames) {
      bool any = false;
      for (const int p : frame.point) any |= p >= 0 && out.result.points[p].ok();
      s.skipped_frames += !any;
    }
  }
  for (std::size_t p = 0; p < num_points; ++p) {
    if (out.origin[p] == SmoothOrigin::kMissing) {
      ++s.missing_points;
    } else {
      ++(out.origin[p] == SmoothOrigin::kMeasured ? s.measured_points : s.filled_points);
      s.valid_after += out.result.points[p].num_valid;
    }
  }
  out.result.summary.num_ok = s.measured_points + s.filled_points;
  out.result.summary.num_valid_observations = s.valid_after;
  s.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace hoikit
