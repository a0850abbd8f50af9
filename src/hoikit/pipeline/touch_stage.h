// The live touch stage (`hoikit touch`, seed 000 end to end): frames from a video
// file, a camera or an image folder (acquire/frame_stream.h) → MediaPipe's hand
// detector (detect/hand_tracker.h, one hand, tracked from frame to frame so the palm
// detector runs only when the hand is lost) → the palm distance with its 1σ, the
// One-Euro filter and the touch events (frame_ranger.h), in one process. Each frame is
// handed to a callback as soon as its events are known, with its latency: from the
// frame's grab (steady clock) to then.
//
// Cost. Decoding runs on a second thread (frame prefetch), so a frame's cost is the
// detector's (the landmark model, and the palm detector on the frames without a
// tracked hand) plus ranging and events, which take microseconds. The summary splits
// the loop's wall time into the stages: waiting for a decoded frame, detection,
// ranging and events, and the callback (writing the line).
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "hoikit/acquire/frame_stream.h"
#include "hoikit/detect/hand_tracker.h"
#include "hoikit/pipeline/range_stream_stage.h"

namespace hoikit {

struct TouchStageOptions {
  // The detector: models, complexity, scores, mirrored input. max_hands is 1 unless
  // changed (the touch follows the best hand; a second one would cost a landmark run).
  HandTrackerOptions tracker = [] {
    HandTrackerOptions o;
    o.max_hands = 1;
    return o;
  }();
  RangeStreamOptions ranging;  // model, touch distances, filter
  FrameStreamOptions frames;   // frame limit, image-folder rate, prefetch

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct TouchFrame {
  RangedFrame ranged;
  std::string image;  // an image folder's file; else empty
  double latency_ms = 0.0;  // grab → events known, milliseconds
  double detect_ms = 0.0;   // the detector on this frame, milliseconds
  bool ran_palm_detector = false;
};

struct TouchStageCallbacks {
  std::function<void(const TouchFrame&)> on_frame;
  // An image of a folder that does not decode (skipped).
  std::function<void(const Error&)> on_skipped_frame;
  // Polled before each frame: true (Ctrl-C) ends the stream.
  const std::atomic<bool>* stop = nullptr;
};

struct TouchStageSummary {
  std::string source;  // FrameStreamInput::Describe()
  std::string model;   // "full" or "lite"
  std::string ranging_model;  // "hoikit", "model1", ...
  long frames = 0, frames_with_hand = 0, ranged = 0, skipped = 0;
  long palm_detector_runs = 0, landmark_runs = 0;
  double latency_median_ms = 0.0, latency_p95_ms = 0.0, latency_max_ms = 0.0;
  // Per frame, milliseconds: the loop's wall time over the frames, and its parts.
  double frame_ms = 0.0;
  double wait_ms = 0.0;    // waiting for the next decoded frame
  double detect_ms = 0.0;  // hand detector
  double range_ms = 0.0;   // ranging, filter, touch events
  double output_ms = 0.0;  // the on_frame callback
  double seconds = 0.0;    // the loop's wall time

  std::string BriefReport() const;
};

// Reads the intrinsics YAML and the ranging calibration (empty: none), opens the
// frames and checks that their size is the camera model's, loads the models, then runs
// to the end of the stream (or `stop`). Throws hoikit::Error: kBadInput for a missing
// or malformed camera model or calibration, a video that cannot be opened, a camera
// model for another image size (naming both sizes), missing hand models; kUsage when
// the ranging model needs what the calibration lacks; kIo for a camera that cannot be
// opened.
TouchStageSummary RunTouch(const FrameStreamInput& input,
                           const std::filesystem::path& camera_yaml,
                           const std::filesystem::path& calibration,
                           const TouchStageOptions& options,
                           const TouchStageCallbacks& callbacks = {});

}  // namespace hoikit
