// The range stream (`hoikit range --camera CAM.yaml --keypoints FILE.jsonl`, seed 000):
// keypoint JSON lines in (a file, or stdin for a live detector), per frame the
// distance of the best-scored hand's palm, its position, the touch state and events,
// and the cursor. Each frame is handed to a callback as soon as it is ranged, so the
// output can drive an interface in real time; a malformed input line is handed to
// another callback and skipped.
//
// Models: hoikit's robust PnP of the palm (palm_pnp_ranging.h; the subject's palm
// when a calibration gives one, the average hand otherwise), or seed 000's model1-4
// (triangle_ranging.h; model2-4 need the SNN of `hoikit range calibrate --fit-...`,
// model4 a subject). Distances are smoothed by a One-Euro filter (one_euro.h) and
// drive the touch state machine (touch.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/ranging/observation.h"
#include "hoikit/ranging/one_euro.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/touch.h"

namespace hoikit {

struct RangeStreamOptions {
  // 0: hoikit's palm PnP ("hoikit"); 1-4: seed 000's model1-model4.
  int paper_model = 0;
  // The device orientation (world_from_cam, intrinsic z-y-x) of the paper models'
  // camera angles; nullopt: the calibration's.
  std::optional<EulerIntrinsicZYX> device;
  TouchOptions touch;  // hover, press and release distances (metres)
  OneEuroOptions filter;
  bool filter_distances = true;  // false: raw per-frame distances

  std::string ModelName() const;  // "hoikit", "model1" ... "model4"
  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// One ranged frame.
struct RangedFrame {
  std::int64_t frame = 0;
  double t = 0.0;                         // seconds, the keypoints' clock
  bool has_hand = false;                  // false: "no_hand"
  RangeStatus status = RangeStatus::kOk;  // with a hand
  // With a distance (status kOk): the filtered and raw distances (metres), the palm in
  // the camera frame scaled to the filtered distance, the filter's lag (seconds).
  std::optional<double> distance;
  double distance_raw = 0.0;
  Eigen::Vector3d palm_in_cam = Eigen::Vector3d::Zero();
  double filter_lag_s = 0.0;
  // hoikit's model: the raw distance's 1σ, metres (frame_ranger.h says how).
  std::optional<double> distance_sigma;
  // hoikit's model with a distance: palm keypoints used, and whose palm layout.
  std::optional<int> used_keypoints;
  // Their weights in the fit, palm keypoints 0, 5, 9, 13, 17 (PalmPose::weight).
  std::array<double, 5> keypoint_weights{};
  LayoutSource layout = LayoutSource::kAverageHand;
  bool snn_refused = false;  // paper models: the SNN would have extrapolated
  // The index tip (or middle MCP) in normalised screen coordinates, when usable.
  std::optional<Eigen::Vector2d> cursor;
  TouchState state = TouchState::kAway;
  std::vector<TouchEvent> events;
};

struct RangeStreamCallbacks {
  std::function<void(const RangedFrame&)> on_frame;
  std::function<void(const Error&)> on_skipped_line;  // a malformed line, skipped
};

struct RangeStreamSummary {
  int frames = 0;
  int ranged = 0;   // frames with a distance
  int skipped = 0;  // malformed lines

  std::string BriefReport() const;
};

// Reads the intrinsics YAML, the calibration JSON (empty: none) and then `keypoints`
// ("-": stdin) to its end. Throws hoikit::Error (kUsage) when the model needs what the
// calibration lacks, (kIo) when a file cannot be read.
RangeStreamSummary RangeKeypointStream(const std::filesystem::path& camera_yaml,
                                       const std::string& keypoints,
                                       const std::filesystem::path& calibration,
                                       const RangeStreamOptions& options,
                                       const RangeStreamCallbacks& callbacks);

}  // namespace hoikit
