// Detections of known points by a ViewSet, with noise and gross errors, for the
// multi-view tests and benchmarks. Deterministic for a given seed. Header-only: the
// test that includes it links hoikit_multiview.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/multiview/evaluation.h"
#include "hoikit/multiview/view_set.h"

namespace hoikit::testing {

struct SyntheticBatch {
  PointBatch batch;
  TriangulationTruth truth;
};

// `num_points` points uniform in a 0.4 m cube at the origin, seen by every view with
// Gaussian noise `sigma_px` per axis; each detection is a gross error with probability
// `gross_fraction`, displaced by 12-150 px in a random direction.
inline SyntheticBatch MakeBatch(const ViewSet& views, int num_points, double sigma_px,
                                double gross_fraction, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> cube(-0.2, 0.2), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma_px);
  SyntheticBatch out;
  for (int p = 0; p < num_points; ++p) {
    const Eigen::Vector3d x(cube(rng), cube(rng), cube(rng));
    out.truth.points.push_back(x);
    for (int v = 0; v < views.size(); ++v) {
      Eigen::Vector2d pixel;
      if (!ProjectToView(views.views[v], x, &pixel)) continue;
      pixel += Eigen::Vector2d(noise(rng), noise(rng));
      const bool gross = unit(rng) < gross_fraction;
      if (gross) {
        const double angle = 2.0 * std::numbers::pi * unit(rng);
        pixel += (12.0 + 138.0 * unit(rng)) *
                 Eigen::Vector2d(std::cos(angle), std::sin(angle));
      }
      ViewObservation o;
      if (!MakeObservation(views, v, pixel, 0.5 + 0.5 * unit(rng), &o)) continue;
      out.batch.observations.push_back(o);
      out.truth.gross.push_back(gross);
    }
    out.batch.EndPoint();
  }
  return out;
}

}  // namespace hoikit::testing
