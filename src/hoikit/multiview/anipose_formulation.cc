#include "hoikit/multiview/anipose_formulation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hoikit/core/median.h"

namespace hoikit {
namespace {

// One coordinate of one keypoint over a track's frames, gaps interpolated linearly
// (the ends held), then median-filtered with reflected ends, as aniposelib's
// interpolate_data and medfilt_data.
std::vector<double> FilteredCoordinate(const HandTrack& track, int keypoint, int axis,
                                       const BatchTriangulation& per_frame, int window) {
  const std::size_t n = track.frames.size();
  std::vector<double> value(n, 0.0);
  std::vector<int> known;
  for (std::size_t f = 0; f < n; ++f) {
    const int p = track.frames[f].point[keypoint];
    if (p >= 0 && per_frame.points[p].ok()) {
      value[f] = per_frame.points[p].point_in_rig(axis);
      known.push_back(static_cast<int>(f));
    }
  }
  if (known.empty()) return {};
  // np.interp: the first and last known values beyond the ends, linear in between.
  std::size_t j = 0;  // known[j] <= f < known[j + 1]
  for (std::size_t f = 0; f < n; ++f) {
    const int i = static_cast<int>(f);
    if (i <= known.front()) {
      value[f] = value[known.front()];
      continue;
    }
    if (i >= known.back()) {
      value[f] = value[known.back()];
      continue;
    }
    while (known[j + 1] <= i) ++j;
    const int a = known[j], b = known[j + 1];
    const double w = static_cast<double>(i - a) / (b - a);
    value[f] = (1.0 - w) * value[a] + w * value[b];
  }
  const int half = window / 2;
  std::vector<double> out(n);
  for (std::size_t f = 0; f < n; ++f) {
    std::vector<double> samples;
    for (int d = -half; d <= half; ++d) {
      int g = static_cast<int>(f) + d;
      if (g < 0) g = -g;
      if (g >= static_cast<int>(n)) g = 2 * (static_cast<int>(n) - 1) - g;
      samples.push_back(value[std::clamp(g, 0, static_cast<int>(n) - 1)]);
    }
    out[f] = Median(std::move(samples));
  }
  return out;
}

}  // namespace

SmoothTriangulationOptions AniposeLikeOptions(const HandBatch& hands,
                                              std::span<const double> row_time,
                                              const BatchTriangulation& per_frame,
                                              const AniposeDefaults& defaults) {
  SmoothTriangulationOptions options;
  options.sigma_px = 1.0;
  options.loss = SmoothLoss::kSoftL1PerAxis;
  options.loss_scale = defaults.reproj_error_threshold_px;
  options.all_views = !defaults.init_ransac;
  options.temporal_order = 1;
  options.bone_lengths = false;
  options.reclassify_rounds = 0;
  options.max_gap_frames = 1 << 20;
  options.function_tolerance = 1e-3;
  options.max_iterations = 100;

  double sum = 0.0, dt_sum = 0.0;
  long count = 0, dt_count = 0;
  for (const HandTrack& track : MakeHandTracks(hands, row_time, options.tracks)) {
    for (std::size_t f = 1; f < track.frames.size(); ++f) {
      dt_sum += track.frames[f].t - track.frames[f - 1].t;
      ++dt_count;
    }
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      for (int axis = 0; axis < 3; ++axis) {
        const std::vector<double> x =
            FilteredCoordinate(track, k, axis, per_frame, defaults.median_filter_frames);
        for (std::size_t f = 1; f < x.size(); ++f) {
          sum += std::abs(x[f] - x[f - 1]);
          ++count;
        }
      }
    }
  }
  if (count > 0 && dt_count > 0 && sum > 0.0) {
    const double mean_step = sum / count, frame_interval = dt_sum / dt_count;
    options.velocity_sigma = mean_step / (defaults.scale_smooth * frame_interval);
  }
  return options;
}

}  // namespace hoikit
