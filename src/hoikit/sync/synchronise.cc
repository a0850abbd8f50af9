#include "hoikit/sync/synchronise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/median.h"

namespace hoikit {
void SyncOptions::Check() const {
  HOIKIT_CHECK_OPTION(SyncOptions, tolerance, tolerance > 0.0);
  HOIKIT_CHECK_OPTION(SyncOptions, reference, reference >= 0);
  HOIKIT_CHECK_OPTION(SyncOptions, mode_halfwidth, mode_halfwidth >= 0.0);
}

double EstimateOffset(const FrameTimes& reference, const FrameTimes& camera, double prior,
                      double mode_halfwidth) {
  const double half_period = 0.5 * MedianFramePeriod(reference);
  std::vector<double> d;
  for (const double t : camera.t) {
    const int i = NearestFrame(reference, t - prior);
    const double difference = t - reference.t[i];
    if (std::abs(difference - prior) <= half_period) d.push_back(difference);
  }
  if (d.empty()) return prior;
  std::sort(d.begin(), d.end());
  // Densest window of width 2 h: the offset at which most frames agree.
  std::size_t best_begin = 0, best_count = 0;
  for (std::size_t begin = 0, end = 0; begin < d.size(); ++begin) {
    while (end < d.size() && d[end] <= d[begin] + 2.0 * mode_halfwidth) ++end;
    if (end - begin > best_count) {
      best_count = end - begin;
      best_begin = begin;
    }
  }
  const double center =
      UpperMedian(std::vector<double>(d.begin() + best_begin,
                                      d.begin() + best_begin + best_count));
  std::vector<double> near;
  for (const double x : d) {
    if (std::abs(x - center) <= mode_halfwidth) near.push_back(x);
  }
  return UpperMedian(std::move(near));
}

SyncResult Synchronise(std::vector<FrameTimes> streams,
                       std::span<const std::optional<double>> event_times,
                       const SyncOptions& options) {
  options.Check();
  if (streams.empty()) ThrowBadInput("synchronise: no timestamp streams");
  if (options.reference >= static_cast<int>(streams.size())) {
    ThrowUsage("synchronise: reference stream " + std::to_string(options.reference) +
               " of " + std::to_string(streams.size()));
  }
  SyncResult result;
  for (FrameTimes& stream : streams) {
    if (stream.frames.size() != stream.t.size()) {
      ThrowBadInput("synchronise: " + stream.camera + ": " +
                    std::to_string(stream.frames.size()) + " frames but " +
                    std::to_string(stream.t.size()) + " timestamps");
    }
    StreamSync sync;
    sync.camera = stream.camera;
    sync.out_of_order = SortByTime(&stream);
    sync.num_frames = static_cast<int>(stream.t.size());
    result.streams.push_back(sync);
  }
  const FrameTimes& reference = streams[options.reference];
  if (reference.t.size() < 2) {
    ThrowBadInput("synchronise: reference stream " + reference.camera + " has " +
                      std::to_string(reference.t.size()) + " frames",
                  {}, "a reference needs at least two frames");
  }
  result.reference = options.reference;
  result.frame_period = MedianFramePeriod(reference);
  const double halfwidth =
      options.mode_halfwidth > 0.0 ? options.mode_halfwidth : 0.25 * options.tolerance;
  const bool have_events = !event_times.empty();
  if (have_events && event_times.size() != streams.size()) {
    ThrowBadInput("synchronise: " + std::to_string(event_times.size()) +
                  " event times for " + std::to_string(streams.size()) + " streams");
  }
  const bool have_reference_event = have_events && event_times[options.reference];
  const double reference_event =
      have_reference_event ? *event_times[options.reference] : 0.0;

  const std::size_t num_rows = reference.t.size();
  result.row_time = reference.t;
  result.row_frames.assign(num_rows, std::vector<std::int64_t>(streams.size(), kNoFrame));
  for (std::size_t c = 0; c < streams.size(); ++c) {
    StreamSync& sync = result.streams[c];
    const FrameTimes& stream = streams[c];
    if (static_cast<int>(c) != options.reference) {
      double prior = 0.0;
      if (have_reference_event && event_times[c]) {
        prior = *event_times[c] - reference_event;
        sync.offset_from_event = true;
      } else if (options.estimate_offsets) {
        result.period_ambiguous = true;
      }
      sync.offset = options.estimate_offsets && !stream.t.empty()
                        ? EstimateOffset(reference, stream, prior, halfwidth)
                        : prior;
    }
    // One-to-one nearest matching within the tolerance.
    std::vector<int> best(num_rows, -1);
    std::vector<double> best_gap(num_rows, std::numeric_limits<double>::infinity());
    for (std::size_t j = 0; j < stream.t.size(); ++j) {
      const double t = stream.t[j] - sync.offset;
      const int row = NearestFrame(reference, t);
      const double gap = std::abs(t - reference.t[row]);
      if (gap <= options.tolerance && gap < best_gap[row]) {
        best_gap[row] = gap;
        best[row] = static_cast<int>(j);
      }
    }
    double sum = 0.0;
    for (std::size_t row = 0; row < num_rows; ++row) {
      if (best[row] < 0) {
        ++sync.missing;
        continue;
      }
      result.row_frames[row][c] = stream.frames[best[row]];
      ++sync.matched;
      sum += best_gap[row];
      sync.max_mismatch = std::max(sync.max_mismatch, best_gap[row]);
    }
    sync.dropped = sync.num_frames - sync.matched;
    sync.mean_mismatch = sync.matched > 0 ? sum / sync.matched : 0.0;
  }
  return result;
}

}  // namespace hoikit
