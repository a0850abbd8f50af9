// One capture from every camera: fire the trigger, grab each camera's frame (in
// parallel), and fire again for the cameras that dropped theirs (seed 004 §5.1: the
// four cameras are triggered together at each step).
#pragma once

#include <functional>
#include <vector>

#include "hoikit/acquire/camera_source.h"
#include "hoikit/acquire/device_types.h"

namespace hoikit {

struct CaptureOptions {
  int max_retriggers = 3;  // triggers after the first, per capture, before giving up

  void Check() const;
};

struct CapturedFrames {
  std::vector<cv::Mat> images;       // one per camera, in the sources' order
  std::vector<TriggerPulse> pulses;  // every trigger fired, in order
  int retriggers = 0;                // pulses.size() - 1
  int dropped = 0;                   // frames the cameras dropped
};

// Fires `trigger` and grabs every camera; cameras that dropped their frame are grabbed
// again after another trigger (the others' extra frame is not used). `request` gives
// kind, index and position; its trigger and attempt fields are filled here. Throws
// Error(kIo) naming the camera that dropped 1 + max_retriggers frames in a row.
CapturedFrames CaptureAll(CameraSources& cameras, FrameRequest request,
                          const std::function<TriggerPulse()>& trigger,
                          const CaptureOptions& options);

}  // namespace hoikit
