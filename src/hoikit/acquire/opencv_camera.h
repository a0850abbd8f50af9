// A camera OpenCV's VideoCapture opens: a V4L2 device by index (0 = /dev/video0) or by
// path, with the resolution, frame rate and exposure set before the first frame.
//
// The driver's queue is set to one buffer (CAP_PROP_BUFFERSIZE, where the backend
// honours it) and one frame is read and discarded before the one returned, so a grab
// returns a frame exposed after the trigger rather than one that waited in the queue.
// A camera wired to the box's trigger line exposes on the pulse; a free-running
// webcam simply delivers its next frame.
#pragma once

#include <memory>
#include <string>

#include "hoikit/acquire/camera_source.h"

namespace hoikit {

struct OpenCvCameraOptions {
  std::string name;    // the session's camera name
  std::string device;  // "0", "1", ... (index) or a path such as /dev/video2
  int width = 0;       // pixels; 0 keeps the driver's default
  int height = 0;      // pixels; 0 keeps the driver's default
  double fps = 0;      // frames per second; 0 keeps the default
  // Exposure time in seconds; 0 leaves auto exposure on. V4L2 takes it in units of
  // 100 us (CAP_PROP_EXPOSURE) with CAP_PROP_AUTO_EXPOSURE = 1 (manual).
  double exposure_s = 0;
  bool grey = true;  // convert to 8-bit grey, as the detectors read it
  int warmup_frames = 5;  // read and discarded after opening (auto exposure settles)

  void Check() const;
};

// Opens the device and reads its first frames. Throws Error(kIo) naming the device
// when it cannot be opened or delivers no frame; Error(kUsage) when a requested
// resolution is not what the driver gives.
std::unique_ptr<CameraSource> OpenOpenCvCamera(const OpenCvCameraOptions& options);

}  // namespace hoikit
