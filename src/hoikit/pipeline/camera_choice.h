// Options that name a camera (calibrate's per-camera model, the sync reference) are
// checked against the cameras there are before any work: a misspelt name is refused
// with the cameras to choose from, never ignored.
#pragma once

#include <string>
#include <vector>

namespace hoikit {

// Throws Error(kUsage) unless `camera` is one of `cameras`: "no camera 'lfet' among
// <among>: left, right" with where.field = `option`, the options-struct field that
// named it (e.g. "CalibrateOptions::model_by_camera"; the CLI says its flag instead).
void RequireKnownCamera(const std::string& camera, const std::vector<std::string>& cameras,
                        const std::string& among, const std::string& option);

}  // namespace hoikit
