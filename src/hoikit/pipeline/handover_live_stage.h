// `hoikit handover --video F | --images DIR | --camera N`: the handover perception of
// handover_stage.h run live, on the networks' detections (handover_network_source.h)
// instead of a session's files: per frame the hands and objects found, the proximity
// gate with its reasons, the gated object's pose from its 9 box keypoints, the state
// and its events, handed to a callback as soon as the frame is done, with its latency
// from the grab.
//
// With `depth_dir` each frame is paired with its aligned depth PNG
// (handover_live_depth.h: by file stem for an image folder, by frame number for a video
// or camera): the gate's depth cue and the positions use it as on a session. A depth
// image of the wrong size or type is reported (naming the file) and the frame is
// processed without depth; a missing one is counted; neither stops the stream. Without
// depth the gate's depth cue is unknown (the overlap and geometric cues decide) and
// positions come from the objects' known sizes and the camera model: give the camera's
// intrinsics for metric positions; without them a pinhole guess (live_camera.h) is used
// and said so in the summary.
//
// With `hand_network_spec` the user's hand network (handover_hand_network.h) runs on the
// gated hand of every gated frame; its MANO parameters and keypoints go with the frame.
#pragma once

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/acquire/frame_stream.h"
#include "hoikit/pipeline/handover_hand_network.h"
#include "hoikit/pipeline/handover_network_source.h"
#include "hoikit/pipeline/handover_processor.h"

namespace hoikit {

struct HandoverLiveOptions {
  HandoverProcessingOptions processing;
  HandoverNetworkOptions networks;
  FrameStreamOptions frames;
  std::filesystem::path camera_yaml;  // empty: GuessLiveCamera
  std::filesystem::path objects_csv;  // empty: DefaultObjectClasses()
  std::filesystem::path depth_dir;    // aligned 16-bit depth PNGs (mm); empty: none
  std::filesystem::path hand_network_spec;  // empty: no hand network
  std::array<std::filesystem::path, 2> hand_models;  // left, right .hkm; empty: stand-in

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandoverLiveFrame {
  const HandoverFrameResult& result;
  const HandoverInput& input;  // the detections it was computed from
  std::string image;           // an image folder's file; else empty
  double latency_ms = 0.0;  // grab → state (and hand network) known, milliseconds
  // Per object of `input`: the median depth of its box (metres; interaction/box_depth.h),
  // when the frame has depth and the box enough valid pixels.
  std::vector<std::optional<double>> object_depth_m;
  const GatedHandNetworkResult* hand_network = nullptr;  // the gated hand's, if run
};

struct HandoverLiveCallbacks {
  std::function<void(const HandoverLiveFrame&)> on_frame;
  std::function<void(const std::string& warning)> on_warning;  // e.g. a skipped image
  const std::atomic<bool>* stop = nullptr;  // polled before each frame (Ctrl-C)
};

struct HandoverLiveSummary {
  std::string source;
  bool camera_guessed = false;
  int frames = 0, skipped = 0;
  int frames_with_hands = 0, frames_with_objects = 0;
  std::map<std::string, int> objects;  // detections per class over all frames
  int gated_frames = 0;
  int keypoint_runs = 0;  // box model runs (only on gated frames)
  int poses_ok = 0;
  bool with_depth = false;
  int depth_ok = 0, depth_missing = 0, depth_bad = 0;  // frames, with depth_dir
  int hand_network_runs = 0, hand_network_failures = 0;
  double latency_median_ms = 0.0, latency_p95_ms = 0.0;
  double frame_ms = 0.0;  // the loop's wall time per frame
  double seconds = 0.0;

  std::string BriefReport() const;
};

// Throws hoikit::Error: kBadInput for a video that cannot be opened, a camera model
// for another image size or malformed, a malformed class table, a missing model, a
// depth folder that does not exist, a hand network spec that does not match its
// network; kIo for a camera that cannot be opened.
HandoverLiveSummary RunHandoverLive(const FrameStreamInput& input,
                                    const HandoverLiveOptions& options,
                                    const HandoverLiveCallbacks& callbacks = {});

}  // namespace hoikit
