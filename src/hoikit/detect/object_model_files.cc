#include "hoikit/detect/object_model_files.h"

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/detect/model_files.h"

namespace hoikit {

ObjectModelFiles FindObjectModels(const std::filesystem::path& dir, BoxCategory category) {
  const std::filesystem::path root = dir.empty() ? DefaultModelsDir() : dir;
  ObjectModelFiles files{
      root / "object_detection_oidv4.onnx",
      root / ("object_detection_3d_" + std::string(BoxCategoryName(category)) + ".onnx")};
  for (const auto& path : {files.detector, files.keypoints}) {
    if (!std::filesystem::is_regular_file(path)) {
      ThrowBadInput("object model not found", ErrorLocation(path.string()),
                    "create the models with `make models` (or scripts/setup.sh), or point "
                    "HOIKIT_MODELS_DIR at the folder that holds them");
    }
  }
  return files;
}

}  // namespace hoikit
