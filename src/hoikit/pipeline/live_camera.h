// The camera model of a live command (`hoikit touch`, `hoikit handover --video`): the
// intrinsics YAML when one is given, checked against the frames' size, else (only
// where the command allows it) a pinhole guess for the frames.
#pragma once

#include <filesystem>
#include <opencv2/core/types.hpp>
#include <string>

#include "hoikit/camera/camera.h"

namespace hoikit {

// Reads `camera_yaml` (io/calibration/intrinsics_yaml.h). Throws Error(kBadInput)
// naming the file and both sizes when its image size is not `frames`, the size of the
// frames of `source` (FrameStreamInput::Describe()).
Camera ReadLiveCamera(const std::filesystem::path& camera_yaml, cv::Size frames,
                      const std::string& source);

// Without intrinsics: a distortion-free pinhole camera with the focal length equal to
// the image width (a horizontal field of view of 53°, a webcam's) and the principal
// point at the image centre. Metric positions from it are rough (docs/handover.md).
Camera GuessLiveCamera(cv::Size frames);

}  // namespace hoikit
