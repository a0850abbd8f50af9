#include "hoikit/io/calibration/mccalib_yaml.h"

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace fs = std::filesystem;

void WriteMcCalibYaml(const fs::path& path, const Rig& rig) {
  YamlWriter w(path);
  w.Comment(" Written by hoikit (docs/formats.md): MC-Calib's calibrated_cameras_data.yml; "
            "camera_pose_matrix is ref_from_cam");
  w.fs() << "nb_camera" << static_cast<int>(rig.cameras.size());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const RigCamera& c = rig.cameras[i];
    if (c.camera.model == CameraModel::kOpenCVRational) {
      ThrowUsage("camera " + c.name + ": MC-Calib has no rational distortion model",
                 "calibrate with --model opencv or fisheye, or use another format");
    }
    w.fs() << "camera_" + std::to_string(i) << "{";
    w.Matrix("camera_matrix", c.camera.CameraMatrix());
    const std::vector<double> d = c.camera.Distortion();
    w.Matrix("distortion_vector",
             Eigen::Map<const Eigen::RowVectorXd>(d.data(), static_cast<int>(d.size())));
    w.fs() << "distortion_type" << (c.camera.model == CameraModel::kFisheye ? 1 : 0);
    w.fs() << "camera_group" << 0;
    w.fs() << "img_width" << c.camera.width << "img_height" << c.camera.height;
    w.Matrix("camera_pose_matrix", c.cam_from_rig.Inverse().ToMatrix4());
    w.String("camera_name", c.name);
    w.fs() << "}";
  }
  w.Commit();
}

Rig ReadMcCalibYaml(const fs::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  const int n = root.Int("nb_camera");
  if (n < 1) root.Fail("nb_camera", "must be at least 1");
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const std::string key = "camera_" + std::to_string(i);
    if (!root.Has(key)) root.Fail(key, "missing: nb_camera is " + std::to_string(n));
    const YamlNode cam = root.Child(key);
    const int type = cam.Int("distortion_type");
    if (type != 0 && type != 1) {
      cam.Fail("distortion_type", "must be 0 (Brown) or 1 (fisheye), got " + std::to_string(type));
    }
    const Eigen::MatrixXd k = cam.Matrix("camera_matrix", 3, 3);
    const Eigen::MatrixXd d = cam.Matrix("distortion_vector", -1, -1);
    const int expected = type == 1 ? 4 : 5;
    if (d.size() != expected) {
      cam.Fail("distortion_vector", "distortion_type " + std::to_string(type) + " takes " +
                                        std::to_string(expected) + " coefficients, got " +
                                        std::to_string(d.size()));
    }
    RigCamera& c = rig.cameras.emplace_back();
    c.name = cam.Has("camera_name") ? cam.String("camera_name") : key;
    c.camera = Camera::Pinhole(type == 1 ? CameraModel::kFisheye : CameraModel::kOpenCV,
                               cam.Int("img_width"), cam.Int("img_height"), k(0, 0), k(1, 1),
                               k(0, 2), k(1, 2));
    c.camera.SetDistortion(std::vector<double>(d.data(), d.data() + d.size()));
    try {
      c.camera.Check();
    } catch (const Error& e) {
      cam.Fail("camera_matrix", e.message());
    }
    const Eigen::MatrixXd pose = cam.Matrix("camera_pose_matrix", 4, 4);
    c.cam_from_rig = Rigid3d::FromMatrix(Eigen::Matrix4d(pose)).Inverse();
  }
  return rig;
}

}  // namespace hoikit
