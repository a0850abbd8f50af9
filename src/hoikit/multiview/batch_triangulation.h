// Robust triangulation of many points (every keypoint of every hand of every frame),
// in parallel, in two passes:
//
//  1. per point, RANSAC (or best subset) with the fixed inlier radius of seed 003
//     (robust_point.h);
//  2. noise-adaptive classification: from the valid views of pass 1, the detector's
//     noise is estimated per view (robustly, from the median reprojection error), and
//     every point is re-classified and refined with a radius of `sigmas` standard
//     deviations of that view's noise (clamped to [min_radius_px, inlier_radius_px]).
//     A gross error that landed inside the 30 px radius of pass 1 (a swapped finger
//     a few millimetres away) is caught here; a good detection stays valid with
//     probability 1 - exp(-sigmas^2 / 2) for Gaussian noise (99.97 % at 4 sigma).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hoikit/multiview/observation.h"
#include "hoikit/multiview/robust_point.h"
#include "hoikit/multiview/view_set.h"

namespace hoikit {

// The observations of many points, flat: point p has observations
// [begin[p], begin[p + 1]).
struct PointBatch {
  std::vector<ViewObservation> observations;
  std::vector<std::uint32_t> begin = {0};

  std::size_t num_points() const { return begin.size() - 1; }
  std::span<const ViewObservation> Point(std::size_t p) const {
    return {observations.data() + begin[p], observations.data() + begin[p + 1]};
  }
  // Closes the current point: the observations appended since the last call.
  void EndPoint() { begin.push_back(static_cast<std::uint32_t>(observations.size())); }
};

struct AdaptiveRadiusOptions {
  // Run pass 2. Without it the result is pass 1 (seed 003 alone).
  bool enabled = true;
  // Radius in standard deviations of the view's noise (per image axis).
  double sigmas = 4.0;
  // Smallest radius, pixels: keeps a sharp detector's radius above its own bias.
  double min_radius_px = 4.0;
  // Fewest valid detections of a view in pass 1 to estimate its own noise; views with
  // fewer use the median over all views.
  int min_samples = 30;

  void Check() const;
};

struct BatchTriangulationOptions {
  RobustTriangulationOptions point;
  AdaptiveRadiusOptions adaptive;
  // Seeds the random pair order (point p uses stream seed * P + p).
  std::uint64_t seed = 0;

  void Check() const;
};

struct BatchTriangulationSummary {
  int num_points = 0;
  int num_ok = 0;
  int num_too_few_views = 0;
  int num_no_consensus = 0;
  long num_observations = 0;
  long num_valid_observations = 0;
  long num_hypotheses = 0;
  // Per view (ViewSet order): noise standard deviation per image axis estimated in
  // pass 1 (pixels; 0 when the view had no valid detection), and the radius of pass 2
  // (pixels; the fixed radius when pass 2 is off).
  std::vector<double> noise_sigma_px;
  std::vector<double> radius_px;
  double seconds = 0.0;  // wall-clock time of both passes
};

struct BatchTriangulation {
  std::vector<RobustPoint> points;  // one per batch point, in order
  BatchTriangulationSummary summary;
};

BatchTriangulation TriangulateBatch(const ViewSet& views, const PointBatch& batch,
                                    const BatchTriangulationOptions& options);

}  // namespace hoikit
