// Multi-camera frame synchronisation by timestamps (seed 003 B.2: nearest-neighbour
// matching of per-frame timestamps, matched frames at most 17 ms apart on TACO).
//
// Clocks: camera c stamps a frame captured at reference-clock time s with
// t_c = s + offset_c. The reference stream has offset 0. Offsets are estimated
//  - coarsely from a shared event (a flash, a clap) when its time is known in each
//    camera's clock: offset_c ~ event_c - event_ref, and
//  - finely by maximising matches: among the differences d = t_c - t_ref between each
//    camera frame and its nearest reference frame (within half a frame period of the
//    coarse offset), the densest window (the offset at which most frames agree) and
//    the median inside it.
// Without an event the offset is known only modulo the frame period for periodic
// streams (every whole-period shift matches as well); the summary says so.
//
// Matching: every reference frame is a row; for each other camera, each of its frames
// (shifted by the offset) goes to its nearest reference frame if they are within the
// tolerance, and each reference frame keeps the nearest such frame (one-to-one).
// Camera frames left over are dropped; rows without a frame of a camera are missing it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hoikit/sync/frame_times.h"

namespace hoikit {

inline constexpr std::int64_t kNoFrame = -1;

struct SyncOptions {
  // Largest accepted difference (seconds, reference clock) between matched frames;
  // TACO's largest is 17 ms.
  double tolerance = 0.017;
  // Index of the reference stream among the inputs.
  int reference = 0;
  // Half-width (seconds) of the window that finds the offset at which most frames
  // agree; a few times the timestamp jitter. 0 = a quarter of the tolerance.
  double mode_halfwidth = 0.0;
  // Estimate each camera's constant offset (otherwise all offsets are 0, or the
  // event's when given).
  bool estimate_offsets = true;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct StreamSync {
  std::string camera;
  int out_of_order = 0;            // frames that were out of timestamp order (now sorted)
  double offset = 0.0;             // seconds, t_camera = t_reference + offset
  bool offset_from_event = false;  // coarse offset from the shared event
  int num_frames = 0;
  int matched = 0;  // frames assigned to a row
  int dropped = 0;  // frames assigned to no row
  int missing = 0;  // rows without a frame of this camera
  // |t_camera - offset - t_reference| over the matched frames, seconds.
  double max_mismatch = 0.0;
  double mean_mismatch = 0.0;
};

struct SyncResult {
  std::vector<StreamSync> streams;  // in input order
  // Per row (one per reference frame, in time order): the reference-clock time and
  // the frame number of each stream (input order), kNoFrame where missing.
  std::vector<double> row_time;
  std::vector<std::vector<std::int64_t>> row_frames;
  int reference = 0;  // index of the reference stream
  double frame_period = 0.0;      // median of the reference stream, seconds
  bool period_ambiguous = false;  // offsets estimated without events
};

// Sorts each stream (counting frames out of order), estimates offsets, matches.
// `event_times`, when not empty, has one entry per stream: the shared event's time in
// that stream's clock, or nullopt when that camera did not see it. Throws
// hoikit::Error (kBadInput) when there are no streams, the reference is out of range
// or has fewer than two frames, or a stream's frames and times differ in length.
SyncResult Synchronise(std::vector<FrameTimes> streams,
                       std::span<const std::optional<double>> event_times,
                       const SyncOptions& options);

// The fine offset estimate alone (see above): `prior` is the coarse offset, seconds.
// Returns the prior when no camera frame is within half a period of it.
double EstimateOffset(const FrameTimes& reference, const FrameTimes& camera, double prior,
                      double mode_halfwidth);

}  // namespace hoikit
