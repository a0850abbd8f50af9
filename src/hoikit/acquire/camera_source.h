// The cameras of the acquisition box behind one interface: OpenCV VideoCapture
// devices (opencv_camera.h), a folder replaying earlier images (folder_camera.h) and
// the simulator's virtual cameras, which render the box world at the gripper's angle
// (pipeline/acquire_sim_cameras.h). The device's trigger line fires them all at once;
// each source then delivers that trigger's frame, or reports it dropped.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace hoikit {

enum class FrameKind {
  kCapture,      // one rotation step of the automatic acquisition
  kCalibration,  // one chessboard view
  kSnapshot,     // a single image from all cameras
  kVideo,        // one frame of a recording
};

// What a frame is taken for, and where the gripper was at its trigger.
struct FrameRequest {
  FrameKind kind = FrameKind::kCapture;
  int index = 0;                // step, view or frame number, from 0
  std::int64_t position = 0;    // gripper position at the trigger, motor steps
  int steps_per_rev = 0;        // the device's motor steps per revolution
  std::uint32_t trigger = 0;    // the device's trigger count (TRIG), 0 when none
  int attempt = 0;              // 0 for the first trigger, then 1, 2, ... retriggers
};

class CameraSource {
 public:
  virtual ~CameraSource() = default;

  // The session's name of the camera (its folder under calib/ and capture/).
  virtual const std::string& Name() const = 0;
  // What it is, for the status line, e.g. "v4l2 /dev/video0 1920x1080".
  virtual std::string Describe() const = 0;
  // The frame of the trigger just fired (8-bit grey or BGR), or an empty cv::Mat when
  // the camera dropped it. Throws Error(kIo) when the camera is gone, Error(kBadInput)
  // when a replayed folder has no image for `request`. Cameras are grabbed in
  // parallel: one source is never called from two threads at once.
  virtual cv::Mat Grab(const FrameRequest& request) = 0;
};

using CameraSources = std::vector<std::unique_ptr<CameraSource>>;

}  // namespace hoikit
