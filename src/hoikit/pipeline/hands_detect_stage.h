// The hands detect stage (`hoikit hands detect`): 21 keypoints per hand with
// MediaPipe's palm detector and landmark model (detect/hand_tracker.h) in one image, a
// folder of images, a video, a live camera, or every camera's capture images of a
// session, as keypoint JSON lines (io/hands/keypoints_jsonl.h).
//
// Images (and a session's capture steps, seconds apart) are separate scenes: the
// tracker is reset before each. A video or camera is tracked from frame to frame unless
// tracking is off. Where the lines go:
//   - a session: SESSION/keypoints/<camera>.jsonl, what `hands triangulate` reads, for
//     every camera with at least one readable image;
//   - otherwise `out`, written atomically at the end; or, when `out` is empty or "-",
//     each frame to the `on_frame` callback as it is processed (a live stream).
// Drawings of the detections go to `draw` as PNG files (io/hands/detection_drawing.h):
// <image stem>.png (drawing_names.h), frame_NNNNNN.png for a stream,
// <camera>/step_NNN.png for a session. Lines of still images name their image file
// ("image") and carry no time.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hoikit/detect/hand_tracker.h"

namespace hoikit {

// Exactly one source of frames.
struct HandsDetectInput {
  enum class Kind { kSession, kImage, kImages, kVideo, kCamera };
  Kind kind = Kind::kImage;
  std::filesystem::path path;  // session folder, image, image folder or video
  int camera_index = 0;        // kCamera: the device index (/dev/videoN)
};

struct HandsDetectOptions {
  // Models, complexity, hands per frame, scores, mirrored input. `track` is replaced:
  // on for a video or camera unless `track_streams` is false, off for images.
  HandTrackerOptions tracker;
  bool track_streams = true;
  // The "camera" of the lines of an image, folder, video or camera source.
  std::string camera_name = "cam0";
  // Stop a video or camera after this many frames; 0: no limit.
  long max_frames = 0;
  // Keypoint JSON lines (not with a session); empty or "-": to `on_frame`.
  std::filesystem::path out;
  // Folder of drawings; empty: none.
  std::filesystem::path draw;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandsDetectCallbacks {
  // A processed frame and whether it has a capture time (a video or camera frame; a
  // still image has none, so its line carries no "t").
  using FrameCallback = std::function<void(const KeypointFrame& frame, bool timed)>;
  // Each processed frame when the lines are not written to a file (see above).
  FrameCallback on_frame;
  // Each image that could not be decoded (skipped), as it is found.
  std::function<void(const std::string& path)> on_unreadable;
  // Polled before each frame: when it becomes true (Ctrl-C) the stage stops and writes
  // what it has.
  const std::atomic<bool>* stop = nullptr;
};

struct HandsDetectSummary {
  long frames = 0;  // frames processed
  long frames_with_hands = 0;
  long hands = 0;
  std::vector<std::string> unreadable;  // image files that could not be decoded
  long palm_detector_runs = 0;
  long landmark_runs = 0;
  ModelComplexity model = ModelComplexity::kFull;
  bool tracking = false;
  double seconds = 0.0;  // detector time, all frames
  // True when the lines went to on_frame; `out` is then "-", else the file or (for a
  // session) the keypoints folder.
  bool lines_to_callback = false;
  std::string out;

  double MsPerFrame() const;  // detector time per frame, 0 without frames
  // Nothing could be processed because every image was unreadable.
  bool AllUnreadable() const { return frames == 0 && !unreadable.empty(); }
  // One paragraph: frames, hands, unreadable images, palm detector runs, speed, model.
  std::string BriefReport() const;
};

// Throws hoikit::Error (kBadInput) for a missing image, folder or video, a folder
// without images, a missing model; (kIo) when a camera cannot be opened or a drawing
// cannot be written.
HandsDetectSummary DetectHands(const HandsDetectInput& input,
                               const HandsDetectOptions& options,
                               const HandsDetectCallbacks& callbacks = {});

}  // namespace hoikit
