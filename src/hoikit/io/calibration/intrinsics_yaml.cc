#include "hoikit/io/calibration/intrinsics_yaml.h"

#include <algorithm>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/calibration/camera_yaml.h"

namespace hoikit {
namespace {

constexpr const char* kCovarianceKey = "parameter_covariance";

Eigen::MatrixXd ReadParamsCovariance(const YamlNode& root, const Camera& camera) {
  const int n = static_cast<int>(camera.params.size());
  const Eigen::MatrixXd c = root.Matrix(kCovarianceKey, n, n);
  const double scale = std::max(c.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  if ((c - c.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    root.Fail(kCovarianceKey, "not symmetric");
  }
  if ((c.diagonal().array() < 0.0).any()) {
    root.Fail(kCovarianceKey, "a negative variance on the diagonal");
  }
  return c;
}

}  // namespace

void WriteIntrinsicsYaml(const std::filesystem::path& path, const Camera& camera,
                         const CalibrationStats* stats,
                         const Eigen::MatrixXd* params_covariance) {
  YamlWriter w(path);
  WriteCameraKeys(w, camera, stats);
  if (params_covariance != nullptr && params_covariance->size() > 0) {
    const auto n = static_cast<Eigen::Index>(camera.params.size());
    if (params_covariance->rows() != n || params_covariance->cols() != n ||
        !params_covariance->allFinite()) {
      throw Error(ErrorKind::kInternal,
                  "refusing to write a parameter covariance that is not " +
                      std::to_string(n) + " x " + std::to_string(n) + " and finite",
                  {path.string(), 0, kCovarianceKey});
    }
    w.Matrix(kCovarianceKey, *params_covariance);
  }
  w.Commit();
}

Intrinsics ReadIntrinsicsYaml(const std::filesystem::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  Intrinsics intrinsics = ReadCameraKeys(root);
  if (root.Has(kCovarianceKey)) {
    intrinsics.params_covariance = ReadParamsCovariance(root, intrinsics.camera);
  }
  return intrinsics;
}

}  // namespace hoikit
