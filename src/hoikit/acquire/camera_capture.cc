#include "hoikit/acquire/camera_capture.h"

#include <fmt/format.h>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"

namespace hoikit {

void CaptureOptions::Check() const {
  HOIKIT_CHECK_OPTION(CaptureOptions, max_retriggers,
                      max_retriggers >= 0 && max_retriggers <= 100);
}

CapturedFrames CaptureAll(CameraSources& cameras, FrameRequest request,
                          const std::function<TriggerPulse()>& trigger,
                          const CaptureOptions& options) {
  options.Check();
  CapturedFrames frames;
  frames.images.resize(cameras.size());
  std::vector<std::size_t> missing(cameras.size());
  for (std::size_t c = 0; c < cameras.size(); ++c) missing[c] = c;
  for (int attempt = 0; !missing.empty(); ++attempt) {
    if (attempt > options.max_retriggers) {
      ThrowIo(fmt::format("camera {} dropped {} frames in a row ({} {})",
                          cameras[missing.front()]->Name(), attempt,
                          request.kind == FrameKind::kCalibration ? "view" : "step",
                          request.index),
              {cameras[missing.front()]->Name()},
              "check the camera's cable, trigger input and exposure time");
    }
    const TriggerPulse pulse = trigger();
    frames.pulses.push_back(pulse);
    request.trigger = pulse.index;
    request.attempt = attempt;
    ParallelFor(0, missing.size(), [&](std::size_t i) {
      frames.images[missing[i]] = cameras[missing[i]]->Grab(request);
    });
    std::vector<std::size_t> still_missing;
    for (const std::size_t c : missing) {
      if (frames.images[c].empty()) still_missing.push_back(c);
    }
    frames.dropped += static_cast<int>(still_missing.size());
    missing = std::move(still_missing);
  }
  frames.retriggers = static_cast<int>(frames.pulses.size()) - 1;
  return frames;
}

}  // namespace hoikit
