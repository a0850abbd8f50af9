#include "hoikit/io/calibration/opencv_stereo_yaml.h"

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace fs = std::filesystem;

void WriteOpenCvStereoYaml(const fs::path& path, const Rig& rig) {
  if (rig.cameras.size() != 2) {
    ThrowUsage("OpenCV's stereo YAML holds two cameras, the rig has " +
                   std::to_string(rig.cameras.size()),
               "use --to kalibr, mccalib, colmap or hoikit for more cameras");
  }
  const Camera& a = rig.cameras[0].camera;
  const Camera& b = rig.cameras[1].camera;
  if (a.model != b.model || a.width != b.width || a.height != b.height) {
    ThrowUsage("OpenCV's stereo YAML holds one distortion model and image size for both "
               "cameras; " + rig.cameras[0].name + " and " + rig.cameras[1].name + " differ");
  }
  YamlWriter w(path);
  w.Comment(" Written by hoikit (docs/formats.md): OpenCV stereo calibration; x2 = R x1 + T");
  w.fs() << "image_width" << a.width << "image_height" << a.height;
  w.fs() << "camera_names" << "[" << rig.cameras[0].name << rig.cameras[1].name << "]";
  w.String("distortion_model", a.model == CameraModel::kFisheye ? "fisheye" : "opencv");
  for (int i = 0; i < 2; ++i) {
    const Camera& c = rig.cameras[i].camera;
    const std::vector<double> d = c.Distortion();
    w.Matrix("M" + std::to_string(i + 1), c.CameraMatrix());
    w.Matrix("D" + std::to_string(i + 1),
             Eigen::Map<const Eigen::RowVectorXd>(d.data(), static_cast<int>(d.size())));
  }
  const Rigid3d cam2_from_cam1 =
      rig.cameras[1].cam_from_rig * rig.cameras[0].cam_from_rig.Inverse();
  w.Matrix("R", cam2_from_cam1.RotationMatrix());
  w.Matrix("T", cam2_from_cam1.translation);
  w.Commit();
}

Rig ReadOpenCvStereoYaml(const fs::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  for (const char* key : {"image_width", "image_height"}) {
    if (!root.Has(key)) {
      root.Fail(key, "missing: OpenCV's stereo files do not store the image size",
                "add image_width and image_height (pixels) to the file");
    }
  }
  const bool fisheye = root.Has("distortion_model") && root.String("distortion_model") == "fisheye";
  if (root.Has("distortion_model") && !fisheye && root.String("distortion_model") != "opencv") {
    root.Fail("distortion_model", "unknown model '" + root.String("distortion_model") +
                                      "' (opencv or fisheye)");
  }
  std::vector<std::string> names = {"cam1", "cam2"};
  if (root.Has("camera_names")) {
    names = root.Strings("camera_names");
    if (names.size() != 2) root.Fail("camera_names", "expected two names");
  }
  Rig rig;
  for (int i = 0; i < 2; ++i) {
    const std::string m = "M" + std::to_string(i + 1), d = "D" + std::to_string(i + 1);
    const Eigen::MatrixXd k = root.Matrix(m, 3, 3);
    const Eigen::MatrixXd dist = root.Matrix(d, -1, -1);
    std::vector<double> coeffs(dist.data(), dist.data() + dist.size());
    CameraModel model = CameraModel::kOpenCV;
    if (fisheye) {
      model = CameraModel::kFisheye;
      if (coeffs.size() != 4) root.Fail(d, "a fisheye camera takes 4 coefficients");
    } else if (coeffs.size() == 4 || coeffs.size() == 5) {
      coeffs.resize(5, 0.0);
    } else if (coeffs.size() == 8) {
      model = CameraModel::kOpenCVRational;
    } else {
      root.Fail(d, "expected 4, 5 or 8 coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6]]), got " +
                       std::to_string(coeffs.size()));
    }
    RigCamera& c = rig.cameras.emplace_back();
    c.name = names[i];
    c.camera = Camera::Pinhole(model, root.Int("image_width"), root.Int("image_height"),
                               k(0, 0), k(1, 1), k(0, 2), k(1, 2));
    c.camera.SetDistortion(coeffs);
    try {
      c.camera.Check();
    } catch (const Error& e) {
      root.Fail(m, e.message());
    }
  }
  const Eigen::Matrix3d r = root.Matrix("R", 3, 3);
  const Eigen::MatrixXd t = root.Matrix("T", -1, -1);
  if (t.size() != 3) root.Fail("T", "expected 3 values");
  rig.cameras[1].cam_from_rig = Rigid3d(r, Eigen::Vector3d(t(0), t(1), t(2)));
  return rig;
}

}  // namespace hoikit
