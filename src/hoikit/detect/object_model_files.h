// Where the converted Objectron models live (tools/models/fetch_and_convert.sh puts
// them beside the hand models, model_files.h).
#pragma once

#include <filesystem>

#include "hoikit/detect/box_keypoint_model.h"

namespace hoikit {

struct ObjectModelFiles {
  std::filesystem::path detector;   // object_detection_oidv4.onnx
  std::filesystem::path keypoints;  // object_detection_3d_<category>.onnx
};

// The files in `dir` (empty = DefaultModelsDir()). Throws Error(kBadInput) naming a
// missing file and saying how to create it.
ObjectModelFiles FindObjectModels(const std::filesystem::path& dir, BoxCategory category);

}  // namespace hoikit
