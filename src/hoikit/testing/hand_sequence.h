// A right hand moving smoothly in front of a test ring (ring_rig.h), detected in every
// view with Gaussian noise and gross errors, as a triangulation batch with its rows'
// times and ground truth: for the smooth triangulation's tests and benchmark.
// Deterministic for a given seed. Header-only: the test that includes it links
// hoikit_multiview.
//
// Motion: the palm centre on a sum of sinusoids (about 0.1 m/s, accelerations below
// 0.3 m/s^2), a slow turn about the vertical, the fingers closing and opening; the
// average adult hand (constant bone lengths). Rig frame, metres; rows are frames at
// `fps`.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "hoikit/core/random.h"
#include "hoikit/hand/hand_model.h"
#include "hoikit/multiview/evaluation.h"
#include "hoikit/multiview/hand_batch.h"
#include "hoikit/multiview/view_set.h"
#include "hoikit/testing/ring_rig.h"

namespace hoikit::testing {

struct HandSequenceOptions {
  int num_frames = 60;
  double fps = 30.0;
  int num_views = 12;
  double noise_px = 2.0;          // per image axis
  double gross_fraction = 0.2;    // per detection: displaced by 12-150 px
  std::vector<int> blank_frames;  // frames whose keypoints no view detects
  std::uint64_t seed = 1;
};

struct HandSequence {
  ViewSet views;
  HandBatch hands;
  std::vector<double> row_time;  // seconds
  TriangulationTruth truth;      // per batch point and observation
  std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>> points;  // per frame
};

inline std::array<Eigen::Vector3d, kNumHandKeypoints> HandAtTime(double t) {
  HandArticulation open =
      PresetArticulation(HandPosePreset::kOpen, 0.0, [] { return 0.0; });
  HandArticulation fist =
      PresetArticulation(HandPosePreset::kFist, 0.0, [] { return 0.0; });
  const double g = 0.5 - 0.5 * std::cos(1.1 * t);
  HandArticulation a = open;
  for (int f = 0; f < 5; ++f) {
    a.abduction[f] = (1 - g) * open.abduction[f] + g * fist.abduction[f];
    for (int j = 0; j < 3; ++j) {
      a.flexion[f][j] = (1 - g) * open.flexion[f][j] + 0.8 * g * fist.flexion[f][j];
    }
  }
  const Eigen::Vector3d centre(0.08 * std::sin(1.3 * t), 0.06 * std::sin(0.9 * t + 1.0),
                               0.03 * std::sin(1.7 * t));
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.4 * std::sin(0.7 * t), Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::array<Eigen::Vector3d, kNumHandKeypoints> points =
      HandKeypointsInHand(AverageHandShape(), a, HandSide::kRight);
  for (Eigen::Vector3d& p : points) p = centre + rotation * p;
  return points;
}

inline HandSequence MakeHandSequence(const HandSequenceOptions& options) {
  HandSequence out;
  out.views = ViewSet::FromRig(RingRig(options.num_views));
  Rng random(options.seed);
  for (int f = 0; f < options.num_frames; ++f) {
    const double t = f / options.fps;
    out.row_time.push_back(t);
    out.points.push_back(HandAtTime(t));
    const bool blank = std::find(options.blank_frames.begin(), options.blank_frames.end(),
                                 f) != options.blank_frames.end();
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      const Eigen::Vector3d& x = out.points.back()[k];
      out.truth.points.push_back(x);
      for (int v = 0; v < out.views.size() && !blank; ++v) {
        Eigen::Vector2d pixel;
        if (!ProjectToView(out.views.views[v], x, &pixel)) continue;
        pixel += options.noise_px * Eigen::Vector2d(random.Normal(), random.Normal());
        const bool gross = random.Uniform() < options.gross_fraction;
        if (gross) {
          const double angle = random.Uniform(0.0, 2.0 * std::numbers::pi);
          pixel += random.Uniform(12.0, 150.0) *
                   Eigen::Vector2d(std::cos(angle), std::sin(angle));
        }
        ViewObservation o;
        if (!MakeObservation(out.views, v, pixel, random.Uniform(0.5, 1.0), &o)) continue;
        out.hands.batch.observations.push_back(o);
        out.truth.gross.push_back(gross);
      }
      out.hands.batch.EndPoint();
      out.hands.keys.push_back({static_cast<std::uint32_t>(f), HandSide::kRight,
                                static_cast<std::uint8_t>(k)});
    }
  }
  out.hands.unmatched_frames.assign(out.views.size(), 0);
  out.hands.duplicate_sides.assign(out.views.size(), 0);
  return out;
}

}  // namespace hoikit::testing
