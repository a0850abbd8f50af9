#include "hoikit/sync/frame_times.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "hoikit/core/median.h"

namespace hoikit {

int SortByTime(FrameTimes* times) {
  int out_of_order = 0;
  double latest = -std::numeric_limits<double>::infinity();
  for (const double t : times->t) {
    if (t < latest) ++out_of_order;
    latest = std::max(latest, t);
  }
  if (out_of_order == 0) return 0;
  std::vector<std::size_t> order(times->t.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return times->t[a] < times->t[b];
  });
  FrameTimes sorted;
  sorted.camera = times->camera;
  for (const std::size_t i : order) {
    sorted.frames.push_back(times->frames[i]);
    sorted.t.push_back(times->t[i]);
  }
  *times = std::move(sorted);
  return out_of_order;
}

double MedianFramePeriod(const FrameTimes& times) {
  if (times.t.size() < 2) return 0.0;
  std::vector<double> intervals;
  for (std::size_t i = 1; i < times.t.size(); ++i) {
    intervals.push_back(times.t[i] - times.t[i - 1]);
  }
  return UpperMedian(std::move(intervals));
}

int NearestFrame(const FrameTimes& times, double t) {
  if (times.t.empty()) return -1;
  const auto it = std::lower_bound(times.t.begin(), times.t.end(), t);
  if (it == times.t.begin()) return 0;
  if (it == times.t.end()) return static_cast<int>(times.t.size()) - 1;
  const int after = static_cast<int>(it - times.t.begin());
  return (t - times.t[after - 1] <= times.t[after] - t) ? after - 1 : after;
}

}  // namespace hoikit
