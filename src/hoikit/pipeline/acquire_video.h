// Recording from every camera at a frame rate, triggered by the box (the menu's video
// start/stop, `hoikit acquire video`): each trigger's frames go to
// SESSION/video/take_NNN/<camera>/NNNNNN.png, and take_NNN/timestamps/<camera>.csv
// holds `frame,timestamp` — the trigger's time on the box's clock in seconds, the
// format `hoikit sync` reads (docs/formats.md), shared by all cameras since one pulse
// triggers them. A frame a camera drops is not retriggered (the next trigger comes
// anyway); it is counted and missing from that camera's table. The timestamp tables
// are rewritten atomically every second and at the end.
//
// The recorder runs on a thread of its own and owns the device and the cameras until
// Stop(): the caller must not use them meanwhile.
#pragma once

#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hoikit/acquire/camera_source.h"
#include "hoikit/acquire/device_client.h"

namespace hoikit {

struct VideoOptions {
  double fps = 5.0;        // triggers per second, (0, 60]
  int png_compression = 1;

  void Check() const;
};

struct VideoSummary {
  std::filesystem::path folder;  // SESSION/video/take_NNN
  int triggers = 0;
  int frames = 0;          // images written, over all cameras
  int dropped_frames = 0;
  int late_triggers = 0;   // triggers fired later than 1.5 frame periods after the last
  double seconds = 0;
  double achieved_fps = 0;  // triggers / seconds
  std::string error;        // why the recording stopped early; empty when it did not
};

class VideoRecorder {
 public:
  VideoRecorder(const std::filesystem::path& session, DeviceClient& device,
                CameraSources& cameras, VideoOptions options);
  ~VideoRecorder();  // stops a running recording
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Creates the next free take folder and starts the thread.
  void Start();
  // False once Stop() was called or the recording ended on an error.
  bool running() const { return running_; }
  // Stops after the frame in progress and returns what was recorded.
  VideoSummary Stop();

 private:
  void Run();
  void WriteTimestamps();

  std::filesystem::path session_;
  DeviceClient& device_;
  CameraSources& cameras_;
  VideoOptions options_;
  std::atomic<bool> running_{false}, stop_{false};
  std::thread thread_;
  std::mutex mutex_;  // summary_, rows_
  VideoSummary summary_;
  std::vector<std::vector<std::pair<int, double>>> rows_;  // per camera: frame, seconds
};

// Records for `seconds` (the scripted `hoikit acquire video`).
VideoSummary RecordVideo(const std::filesystem::path& session, DeviceClient& device,
                         CameraSources& cameras, const VideoOptions& options,
                         double seconds);

}  // namespace hoikit
