#include "hoikit/io/calibration/intrinsics_yaml.h"

#include "hoikit/io/calibration/camera_yaml.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {

void WriteIntrinsicsYaml(const std::filesystem::path& path, const Camera& camera,
                         const CalibrationStats* stats) {
  YamlWriter w(path);
  WriteCameraKeys(w, camera, stats);
  w.Commit();
}

Intrinsics ReadIntrinsicsYaml(const std::filesystem::path& path) {
  const YamlFile file(path);
  return ReadCameraKeys(YamlNode::Root(file));
}

}  // namespace hoikit
