#include "hoikit/multiview/robust_point.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"
#include "hoikit/geometry/triangulation.h"

namespace hoikit {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Support {
  std::uint64_t mask = 0;
  int count = 0;
  double total_error = kInfinity;

  bool BetterThan(const Support& other) const {
    return count > other.count ||
           (count == other.count && total_error < other.total_error);
  }
};

// Views whose detection lies within their radius of the projection of x.
template <typename RadiusOf>
Support Classify(const ViewSet& views, std::span<const ViewObservation> observations,
                 const Eigen::Vector3d& x, const RadiusOf& radius_of) {
  Support support;
  support.total_error = 0.0;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const double error = ReprojectionErrorPx(views, observations[i], x);
    if (error < radius_of(observations[i])) {
      support.mask |= std::uint64_t{1} << i;
      ++support.count;
      support.total_error += error;
    }
  }
  return support;
}

double MeanError(const ViewSet& views, std::span<const ViewObservation> observations,
                 const Eigen::Vector3d& x, std::uint64_t mask) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!(mask >> i & 1)) continue;
    sum += ReprojectionErrorPx(views, observations[i], x);
    ++count;
  }
  return count > 0 ? sum / count : kInfinity;
}

// Refine on the valid set, re-classify against the refined point, repeat until the
// set is stable (or max_rounds).
template <typename RadiusOf>
RobustPoint RefineAndReclassify(const ViewSet& views,
                                std::span<const ViewObservation> observations,
                                Eigen::Vector3d x, Support support,
                                const RadiusOf& radius_of,
                                const RobustTriangulationOptions& options) {
  RobustPoint result;
  result.status = PointStatus::kNoConsensus;
  for (int round = 0; round < options.max_rounds && support.count >= 2; ++round) {
    Eigen::Vector3d refined = x;
    const bool ok =
        options.refine
            ? RefinePoint(views, observations, support.mask, options.refinement, &refined)
            : TriangulateLinear(views, observations, support.mask, &refined,
                                options.refinement.min_depth);
    if (!ok) break;
    x = refined;
    const Support next = Classify(views, observations, x, radius_of);
    const bool stable = next.mask == support.mask;
    support = next;
    result.status = PointStatus::kOk;
    if (stable) break;
  }
  if (support.count < 2 || result.status != PointStatus::kOk) {
    result.status = PointStatus::kNoConsensus;
    return result;
  }
  result.point_in_rig = x;
  result.valid = support.mask;
  result.num_valid = support.count;
  result.reprojection_error_px = MeanError(views, observations, x, support.mask);
  return result;
}

}  // namespace

std::string_view ToString(RobustMethod method) {
  switch (method) {
    case RobustMethod::kRansac:
      return "ransac";
    case RobustMethod::kBestSubset:
      return "subset";
  }
  return "unknown";
}

bool ParseRobustMethod(std::string_view name, RobustMethod* method) {
  if (name == "ransac") {
    *method = RobustMethod::kRansac;
  } else if (name == "subset") {
    *method = RobustMethod::kBestSubset;
  } else {
    return false;
  }
  return true;
}

std::string_view ToString(PointStatus status) {
  switch (status) {
    case PointStatus::kOk:
      return "ok";
    case PointStatus::kTooFewViews:
      return "too few views";
    case PointStatus::kNoConsensus:
      return "no consensus";
  }
  return "unknown";
}

void RobustTriangulationOptions::Check() const {
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, inlier_radius_px,
                      inlier_radius_px > 0.0);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, exhaustive_pairs,
                      exhaustive_pairs >= 0);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, max_hypotheses, max_hypotheses >= 1);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, confidence,
                      confidence > 0.0 && confidence < 1.0);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, min_ray_angle,
                      min_ray_angle >= 0.0 && min_ray_angle < 3.14159);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, min_depth, min_depth >= 0.0);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, max_rounds, max_rounds >= 1);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, subset_max_error_px,
                      subset_max_error_px > 0.0);
  HOIKIT_CHECK_OPTION(RobustTriangulationOptions, max_subsets, max_subsets >= 1);
  refinement.Check();
}

double ReprojectionErrorPx(const ViewSet& views, const ViewObservation& observation,
                           const Eigen::Vector3d& point_in_rig) {
  Eigen::Vector2d pixel;
  if (!ProjectToView(views.views[observation.view], point_in_rig, &pixel)) {
    return kInfinity;
  }
  return (pixel - observation.pixel).norm();
}

RobustPoint TriangulateRobust(const ViewSet& views,
                              std::span<const ViewObservation> observations,
                              const RobustTriangulationOptions& options,
                              std::uint64_t stream) {
  return options.method == RobustMethod::kRansac
             ? TriangulateRansac(views, observations, options, stream)
             : TriangulateBestSubset(views, observations, options);
}

RobustPoint TriangulateRansac(const ViewSet& views,
                              std::span<const ViewObservation> observations,
                              const RobustTriangulationOptions& options,
                              std::uint64_t stream) {
  assert(observations.size() <= kMaxViewsPerPoint);
  const int n = static_cast<int>(observations.size());
  RobustPoint result;
  if (n < 2) return result;  // kTooFewViews

  // The candidate pairs; a partial Fisher-Yates shuffle draws them without repeats.
  std::array<std::pair<std::uint8_t, std::uint8_t>,
             kMaxViewsPerPoint*(kMaxViewsPerPoint - 1) / 2>
      pairs;
  int num_pairs = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      pairs[num_pairs++] = {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(j)};
    }
  }
  const bool exhaustive = num_pairs <= options.exhaustive_pairs;
  const int budget = exhaustive ? num_pairs : std::min(num_pairs, options.max_hypotheses);
  // The same stream gives the same pair order.
  Rng rng = Rng::FromState(stream * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL);
  const double log_miss = std::log(1.0 - options.confidence);
  const auto radius_of = [&](const ViewObservation&) { return options.inlier_radius_px; };

  Support best;
  Eigen::Vector3d best_x = Eigen::Vector3d::Zero();
  int needed = budget;
  for (int k = 0; k < budget && k < needed; ++k) {
    if (!exhaustive) {
      // Uniform in [k, num_pairs): the top 32 random bits scaled by the count.
      const std::uint64_t count = static_cast<std::uint64_t>(num_pairs - k);
      const int pick = k + static_cast<int>((rng.Next() >> 32) * count >> 32);
      std::swap(pairs[k], pairs[pick]);
    }
    const auto [a, b] = pairs[k];
    ++result.num_hypotheses;
    const std::uint64_t pair_mask = (std::uint64_t{1} << a) | (std::uint64_t{1} << b);
    Eigen::Vector3d x;
    if (!TriangulateLinear(views, observations, pair_mask, &x, options.min_depth))
      continue;
    if (TriangulationAngle(views.views[observations[a].view].center_in_rig,
                           views.views[observations[b].view].center_in_rig,
                           x) < options.min_ray_angle) {
      continue;
    }
    const Support support = Classify(views, observations, x, radius_of);
    if (!support.BetterThan(best)) continue;
    best = support;
    best_x = x;
    if (!exhaustive) {
      // Probability that a random pair is all-inlier, given `count` inliers of n.
      const double w = static_cast<double>(best.count) / n;
      const double p_pair = w * (best.count - 1.0) / (n - 1.0);
      if (p_pair >= 1.0) {
        needed = 0;
      } else if (p_pair > 0.0) {
        const double bound = std::ceil(log_miss / std::log1p(-p_pair));
        needed = bound < budget ? static_cast<int>(bound) : budget;
      }
    }
  }
  if (best.count < 2) {
    result.status = PointStatus::kNoConsensus;
    return result;
  }
  const int num_hypotheses = result.num_hypotheses;
  result = RefineAndReclassify(views, observations, best_x, best, radius_of, options);
  result.num_hypotheses = num_hypotheses;
  return result;
}

RobustPoint TriangulateBestSubset(const ViewSet& views,
                                  std::span<const ViewObservation> observations,
                                  const RobustTriangulationOptions& options) {
  assert(observations.size() <= kMaxViewsPerPoint);
  const int n = static_cast<int>(observations.size());
  RobustPoint result;
  if (n < 2) return result;
  int tried = 0;
  for (int size = n; size >= 2 && tried < options.max_subsets; --size) {
    std::uint64_t best_mask = 0;
    double best_error = kInfinity;
    Eigen::Vector3d best_x = Eigen::Vector3d::Zero();
    // Gosper's hack: every n-bit mask with `size` bits set, in increasing order.
    std::uint64_t mask =
        (size == 64) ? ~std::uint64_t{0} : (std::uint64_t{1} << size) - 1;
    const std::uint64_t limit = (n == 64) ? 0 : std::uint64_t{1} << n;
    while ((limit == 0 || mask < limit) && tried < options.max_subsets) {
      ++tried;
      Eigen::Vector3d x;
      if (TriangulateLinear(views, observations, mask, &x, options.min_depth)) {
        const double error = MeanError(views, observations, x, mask);
        if (error < best_error) {
          best_error = error;
          best_mask = mask;
          best_x = x;
        }
      }
      const std::uint64_t c = mask & (~mask + 1);
      const std::uint64_t r = mask + c;
      if (r == 0) break;
      mask = (((r ^ mask) >> 2) / c) | r;
    }
    if (best_error < options.subset_max_error_px) {
      Eigen::Vector3d x = best_x;
      if (options.refine) {
        RefinePoint(views, observations, best_mask, options.refinement, &x);
      }
      result.status = PointStatus::kOk;
      result.point_in_rig = x;
      result.valid = best_mask;
      result.num_valid = PopCount(best_mask);
      result.reprojection_error_px = MeanError(views, observations, x, best_mask);
      result.num_hypotheses = tried;
      return result;
    }
  }
  result.status = PointStatus::kNoConsensus;
  result.num_hypotheses = tried;
  return result;
}

RobustPoint ClassifyAndRefine(const ViewSet& views,
                              std::span<const ViewObservation> observations,
                              const Eigen::Vector3d& start_in_rig,
                              std::span<const double> radius_px_per_view,
                              const RobustTriangulationOptions& options) {
  assert(observations.size() <= kMaxViewsPerPoint);
  const auto radius_of = [&](const ViewObservation& o) {
    return radius_px_per_view[static_cast<std::size_t>(o.view)];
  };
  const Support support = Classify(views, observations, start_in_rig, radius_of);
  if (support.count < 2) {
    RobustPoint result;
    result.status = PointStatus::kNoConsensus;
    return result;
  }
  return RefineAndReclassify(views, observations, start_in_rig, support, radius_of,
                             options);
}

}  // namespace hoikit
