// Frames for the live commands (`hoikit touch`, `hoikit handover --video`): a video
// file (cv::VideoCapture), a camera by index, or a folder of images in name order, one
// frame at a time with its capture time. `hoikit hands detect` has its own loop
// (pipeline/hands_detect_stage.h).
//
// Times. Every frame carries the steady clock at its grab (`captured`): a live
// command's latency is measured from it to the moment the frame's result is ready. Its
// stream time `t` (seconds, from 0, what filters and trackers use) is the container's
// timestamp for a video file (CAP_PROP_POS_MSEC; frame / fps when the container gives
// none), the steady clock since the first grab for a camera, and index / images_fps
// for an image folder.
//
// With `prefetch` a second thread decodes the next frames while the caller works on
// this one (frame_prefetch.h): decode then costs the caller nothing as long as it is
// faster than the caller. A frame's `captured` is still the time of its own grab, so
// the time it waited in the queue counts in the latency.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace hoikit {

struct FrameStreamInput {
  enum class Kind { kVideo, kCamera, kImages };
  Kind kind = Kind::kVideo;
  std::filesystem::path path;  // the video file or the image folder
  int camera_index = 0;        // kCamera: /dev/videoN

  // "video clip.avi", "camera 0", "images DIR".
  std::string Describe() const;
};

struct FrameStreamOptions {
  long max_frames = 0;      // stop after this many frames; 0: no limit
  double images_fps = 30;   // the frame rate an image folder stands for, frames/s
  bool prefetch = true;     // decode ahead on a second thread
  int prefetch_frames = 1;  // at most this many decoded frames wait (>= 1)

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct StreamFrame {
  std::int64_t index = 0;  // from 0, in stream order
  double t = 0.0;          // stream time, seconds (see above)
  std::chrono::steady_clock::time_point captured;  // the grab
  cv::Mat bgr;             // 8-bit, 3 channels, BGR
  std::string name;        // an image folder: the file; else empty
};

class FrameStream {
 public:
  virtual ~FrameStream() = default;
  // The next frame, or nullopt at the end (or after max_frames). Throws
  // Error(kBadInput) naming an image of the folder that does not decode (the stream
  // stays usable: the next call goes on with the next image), Error(kIo) when a camera
  // stops delivering.
  virtual std::optional<StreamFrame> Next() = 0;
  // The size of the frames (that of the first frame), pixels.
  virtual cv::Size FrameSize() const = 0;
  virtual std::string Describe() const = 0;
};

// Opens the source and reads its first frame (so that its size is known). Throws
// Error(kBadInput) naming the file for a video that does not exist or cannot be
// decoded, or a folder without images; Error(kIo) for a camera that cannot be opened
// or delivers no frame.
std::unique_ptr<FrameStream> OpenFrameStream(const FrameStreamInput& input,
                                             const FrameStreamOptions& options = {});

}  // namespace hoikit
