#include "hoikit/ranging/online_bias.h"

#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/ranging/palm_pnp_ranging.h"

namespace hoikit {

void OnlineBiasOptions::Check() const {
  HOIKIT_CHECK_OPTION(OnlineBiasOptions, window_s, window_s > 0);
  HOIKIT_CHECK_OPTION(OnlineBiasOptions, max_gap_s, max_gap_s > 0);
  HOIKIT_CHECK_OPTION(OnlineBiasOptions, max_jump, max_jump > 0);
  HOIKIT_CHECK_OPTION(OnlineBiasOptions, min_window_frames, min_window_frames >= 3);
  fit.Check();
}

DetectorBias EstimateDetectorBiasOnline(const std::vector<PalmObservation>& frames,
                                        const std::vector<double>& t,
                                        const OnlineBiasOptions& options) {
  options.Check();
  DetectorBiasOptions fit = options.fit;
  fit.measured_response = true;
  if (frames.size() != t.size()) {
    ThrowBadInput("online detector bias: " + std::to_string(frames.size()) +
                  " frames but " + std::to_string(t.size()) + " timestamps");
  }
  // Windows: runs of frames with all five palm keypoints and a raw distance.
  std::vector<std::vector<std::size_t>> windows;
  double start = 0.0, last_t = 0.0, last_d = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].NumUsablePalmKeypoints() < 5) continue;
    // The average hand's palm: a fixed scale, so the raw distance moves only with the
    // hand (a world-landmark layout rescales it in every frame).
    const PalmPose raw =
        SolvePalmPose(frames[i], AveragePalmLayout(frames[i].side), options.fit.pose);
    if (raw.status != RangeStatus::kOk) continue;
    const bool cut = windows.empty() || !(t[i] - last_t <= options.max_gap_s) ||
                     t[i] < last_t || t[i] - start > options.window_s ||
                     std::abs(std::log(raw.distance / last_d)) > options.max_jump;
    if (cut) {
      windows.emplace_back();
      start = t[i];
    }
    windows.back().push_back(i);
    last_t = t[i];
    last_d = raw.distance;
  }
  std::vector<PalmObservation> used;
  std::vector<int> groups;
  int id = 0;
  for (const auto& w : windows) {
    if (static_cast<int>(w.size()) < options.min_window_frames) continue;
    for (std::size_t i : w) {
      used.push_back(frames[i]);
      groups.push_back(id);
    }
    ++id;
  }
  // The window's true distance is its fixed effect: any positive constant stands in.
  const std::vector<double> unit(used.size(), 1.0);
  return EstimateDetectorBias(used, unit, groups, fit);
}

}  // namespace hoikit
