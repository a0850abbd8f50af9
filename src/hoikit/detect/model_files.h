// Where the converted hand models live and which ones to load. The models are made at
// setup (tools/models/fetch_and_convert.sh, run by scripts/setup.sh and `make models`)
// into the build tree, never committed.
#pragma once

#include <filesystem>
#include <string_view>

namespace hoikit {

// MediaPipe's model_complexity: lite (0) is faster, full (1) more accurate.
enum class ModelComplexity { kLite, kFull };

std::string_view ModelComplexityName(ModelComplexity complexity);  // "lite" / "full"

struct HandModelFiles {
  std::filesystem::path palm_detector;  // palm_detection_<complexity>.onnx
  std::filesystem::path landmarks;      // hand_landmark_<complexity>.onnx
};

// The models folder: $HOIKIT_MODELS_DIR when set, else the build tree's models/ that
// setup fills (fixed at configure time).
std::filesystem::path DefaultModelsDir();

// The files of `complexity` in `dir` (empty = DefaultModelsDir()). Throws
// Error(kBadInput) naming a missing file and saying how to create it.
HandModelFiles FindHandModels(const std::filesystem::path& dir,
                              ModelComplexity complexity);

}  // namespace hoikit
