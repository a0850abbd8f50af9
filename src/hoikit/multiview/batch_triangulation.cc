#include "hoikit/multiview/batch_triangulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "hoikit/core/check.h"
#include "hoikit/core/median.h"
#include "hoikit/core/parallel.h"

namespace hoikit {
namespace {

// Points per parallel task: large enough that scheduling costs nothing.
constexpr std::size_t kChunk = 256;

void ForEachPoint(std::size_t num_points, const std::function<void(std::size_t)>& body) {
  const std::size_t num_chunks = (num_points + kChunk - 1) / kChunk;
  ParallelFor(0, num_chunks, [&](std::size_t chunk) {
    const std::size_t end = std::min(num_points, (chunk + 1) * kChunk);
    for (std::size_t p = chunk * kChunk; p < end; ++p) body(p);
  });
}

// Sigma of Rayleigh-distributed residuals that pass 1 contaminated with gross errors
// inside its wide radius: a first estimate from the median, then the median of the
// residuals below 4 first-estimate sigmas (which drops the gross errors and only
// 0.03 % of a Rayleigh sample).
double RobustRayleighSigma(std::vector<double> residuals) {
  const double rayleigh_median = std::sqrt(2.0 * std::numbers::ln2);
  const double first = UpperMedian(residuals) / rayleigh_median;
  std::erase_if(residuals, [&](double r) { return r > 4.0 * first; });
  return residuals.empty() ? first : UpperMedian(std::move(residuals)) / rayleigh_median;
}

// Per-axis noise sigma of each view from the valid residuals of pass 1. For isotropic
// Gaussian noise the residual norm is Rayleigh, median = sigma sqrt(2 ln 2); a point
// refined on m views keeps 2m - 3 degrees of freedom of its 2m residuals, so each
// residual is scaled by 1 / sqrt(1 - 3 / (2m)) first.
std::vector<double> EstimateNoise(const ViewSet& views, const PointBatch& batch,
                                  const std::vector<RobustPoint>& points,
                                  int min_samples) {
  std::vector<std::vector<double>> residuals(views.views.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    const RobustPoint& point = points[p];
    if (!point.ok() || point.num_valid < 3) continue;
    const double scale = 1.0 / std::sqrt(1.0 - 1.5 / point.num_valid);
    const std::span<const ViewObservation> observations = batch.Point(p);
    for (std::size_t i = 0; i < observations.size(); ++i) {
      if (!(point.valid >> i & 1)) continue;
      residuals[observations[i].view].push_back(
          scale * ReprojectionErrorPx(views, observations[i], point.point_in_rig));
    }
  }
  std::vector<double> sigma(views.views.size(), 0.0);
  std::vector<double> all;
  for (std::size_t v = 0; v < residuals.size(); ++v) {
    all.insert(all.end(), residuals[v].begin(), residuals[v].end());
    if (static_cast<int>(residuals[v].size()) >= min_samples) {
      sigma[v] = RobustRayleighSigma(std::move(residuals[v]));
    }
  }
  const double global = all.empty() ? 0.0 : RobustRayleighSigma(std::move(all));
  for (std::size_t v = 0; v < sigma.size(); ++v) {
    if (sigma[v] == 0.0) sigma[v] = global;
  }
  return sigma;
}

}  // namespace

void AdaptiveRadiusOptions::Check() const {
  HOIKIT_CHECK_OPTION(AdaptiveRadiusOptions, sigmas, sigmas > 0.0);
  HOIKIT_CHECK_OPTION(AdaptiveRadiusOptions, min_radius_px, min_radius_px > 0.0);
  HOIKIT_CHECK_OPTION(AdaptiveRadiusOptions, min_samples, min_samples >= 1);
}

void BatchTriangulationOptions::Check() const {
  point.Check();
  adaptive.Check();
}

BatchTriangulation TriangulateBatch(const ViewSet& views, const PointBatch& batch,
                                    const BatchTriangulationOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  BatchTriangulation result;
  const std::size_t num_points = batch.num_points();
  result.points.resize(num_points);
  const std::uint64_t seed_base = options.seed * 0x100000001b3ULL;
  ForEachPoint(num_points, [&](std::size_t p) {
    result.points[p] =
        TriangulateRobust(views, batch.Point(p), options.point, seed_base + p);
  });

  BatchTriangulationSummary& summary = result.summary;
  summary.radius_px.assign(views.views.size(), options.point.inlier_radius_px);
  summary.noise_sigma_px =
      EstimateNoise(views, batch, result.points, options.adaptive.min_samples);
  if (options.adaptive.enabled) {
    for (std::size_t v = 0; v < summary.radius_px.size(); ++v) {
      summary.radius_px[v] =
          std::clamp(options.adaptive.sigmas * summary.noise_sigma_px[v],
                     options.adaptive.min_radius_px, options.point.inlier_radius_px);
    }
    ForEachPoint(num_points, [&](std::size_t p) {
      RobustPoint& point = result.points[p];
      if (!point.ok()) return;
      const int num_hypotheses = point.num_hypotheses;
      point = ClassifyAndRefine(views, batch.Point(p), point.point_in_rig,
                                summary.radius_px, options.point);
      point.num_hypotheses = num_hypotheses;
    });
  }

  summary.num_points = static_cast<int>(num_points);
  summary.num_observations = static_cast<long>(batch.observations.size());
  for (const RobustPoint& point : result.points) {
    summary.num_hypotheses += point.num_hypotheses;
    switch (point.status) {
      case PointStatus::kOk:
        ++summary.num_ok;
        summary.num_valid_observations += point.num_valid;
        break;
      case PointStatus::kTooFewViews:
        ++summary.num_too_few_views;
        break;
      case PointStatus::kNoConsensus:
        ++summary.num_no_consensus;
        break;
    }
  }
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hoikit
