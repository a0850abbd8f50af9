// The hand detector's models and the committed hand photographs, for the detector
// tests. Header-only: the test that includes it links hoikit_detect.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "hoikit/detect/model_files.h"

namespace hoikit::testing {

// True when the converted models are in DefaultModelsDir().
inline bool ModelsPresent() {
  const std::filesystem::path dir = DefaultModelsDir();
  for (const char* name : {"palm_detection_full.onnx", "palm_detection_lite.onnx",
                           "hand_landmark_full.onnx", "hand_landmark_lite.onnx"}) {
    if (!std::filesystem::is_regular_file(dir / name)) return false;
  }
  return true;
}

inline std::string MissingModelsMessage() {
  return "hand models not found in " + DefaultModelsDir().string() +
         ": create them with `make models` (or scripts/setup.sh; HOIKIT_MODELS_DIR to "
         "use another folder)";
}

// tests/data/hands/<name> of the source tree ($HOIKIT_SOURCE_DIR, set by CTest).
inline std::filesystem::path HandPhoto(const std::string& name) {
  const char* root = std::getenv("HOIKIT_SOURCE_DIR");
  return std::filesystem::path(root ? root : ".") / "tests/data/hands" / name;
}

}  // namespace hoikit::testing

#define HOIKIT_SKIP_WITHOUT_MODELS()                                     \
  do {                                                                   \
    if (!::hoikit::testing::ModelsPresent())                             \
      GTEST_SKIP() << ::hoikit::testing::MissingModelsMessage();         \
  } while (0)
