// Fault injection for cameras: a source that drops some of its frames, the same ones
// for the same seed, so that the retriggering of camera_capture.h can be tested and
// shown (hoikit acquire --camera-drop-rate).
#pragma once

#include <cstdint>
#include <memory>

#include "hoikit/acquire/camera_source.h"

namespace hoikit {

// A camera that drops frames at `rate` (0-1), the same ones for the same seed: frame
// (kind, index, attempt) of camera `name` is dropped when a hash of them and `seed`
// falls below the rate. Returns `camera` itself when
// the rate is 0; Error(kUsage) unless 0 <= rate < 1.
std::unique_ptr<CameraSource> WithDroppedFrames(std::unique_ptr<CameraSource> camera,
                                                double rate, std::uint64_t seed);

}  // namespace hoikit
