#include "hoikit/detect/model_files.h"

#include <cstdlib>
#include <string>

#include "hoikit/core/error.h"

#ifndef HOIKIT_MODELS_DIR
#define HOIKIT_MODELS_DIR "build/models"
#endif

namespace hoikit {

std::string_view ModelComplexityName(ModelComplexity complexity) {
  return complexity == ModelComplexity::kLite ? "lite" : "full";
}

std::filesystem::path DefaultModelsDir() {
  if (const char* env = std::getenv("HOIKIT_MODELS_DIR");
      env != nullptr && *env != '\0') {
    return env;
  }
  return HOIKIT_MODELS_DIR;
}

HandModelFiles FindHandModels(const std::filesystem::path& dir,
                              ModelComplexity complexity) {
  const std::filesystem::path root = dir.empty() ? DefaultModelsDir() : dir;
  const std::string suffix = std::string(ModelComplexityName(complexity)) + ".onnx";
  HandModelFiles files{root / ("palm_detection_" + suffix),
                       root / ("hand_landmark_" + suffix)};
  for (const auto& path : {files.palm_detector, files.landmarks}) {
    if (!std::filesystem::is_regular_file(path)) {
      ThrowBadInput(
          "hand model not found", ErrorLocation(path.string()),
          "create the models with `make models` (or scripts/setup.sh), or point "
          "--models / HOIKIT_MODELS_DIR at the folder that holds them");
    }
  }
  return files;
}

}  // namespace hoikit
