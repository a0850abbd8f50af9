// The converted Objectron models, for the object detector tests. Header-only: the test
// that includes it links hoikit_detect.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "hoikit/detect/model_files.h"

namespace hoikit::testing {

// True when DefaultModelsDir() holds <stem>.onnx.
inline bool ModelPresent(const std::string& stem) {
  return std::filesystem::is_regular_file(DefaultModelsDir() / (stem + ".onnx"));
}

inline bool ObjectModelsPresent() {
  for (const char* stem : {"object_detection_oidv4", "object_detection_3d_cup",
                           "object_detection_3d_camera", "object_detection_3d_chair",
                           "object_detection_3d_sneakers"}) {
    if (!ModelPresent(stem)) return false;
  }
  return true;
}

inline std::string MissingModelMessage(const std::string& stem) {
  return stem + ".onnx not found in " + DefaultModelsDir().string() +
         ": create the models with `make models` (or scripts/setup.sh; HOIKIT_MODELS_DIR "
         "to use another folder)";
}

// tests/data/<folder>/<name> of the source tree ($HOIKIT_SOURCE_DIR, set by CTest).
inline std::filesystem::path TestPhoto(const std::string& folder, const std::string& name) {
  const char* root = std::getenv("HOIKIT_SOURCE_DIR");
  return std::filesystem::path(root ? root : ".") / "tests/data" / folder / name;
}

}  // namespace hoikit::testing

#define HOIKIT_SKIP_WITHOUT_OBJECT_MODELS()                                          \
  do {                                                                               \
    if (!::hoikit::testing::ObjectModelsPresent())                                   \
      GTEST_SKIP() << ::hoikit::testing::MissingModelMessage("object_detection_oidv4"); \
  } while (0)
