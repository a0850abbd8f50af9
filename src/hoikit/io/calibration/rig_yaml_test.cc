#include "hoikit/io/calibration/rig_yaml.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>

#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ExpectSamePose;

using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

RigFile SomeRig() {
  RigFile file;
  const char* names[] = {"left", "right", "top", "front"};
  for (int i = 0; i < 4; ++i) {
    RigCamera c;
    c.name = names[i];
    c.camera =
        Camera::Pinhole(i == 2 ? CameraModel::kFisheye : CameraModel::kOpenCV, 1920, 1080,
                        900.0 + i / 3.0, 901.0 + i / 7.0, 960.1, 540.3);
    std::vector<double> d(c.camera.params.size() - 4, -0.1 / (i + 3));
    c.camera.SetDistortion(d);
    c.cam_from_rig = Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(
                                 0.4 + i, Eigen::Vector3d(1, -2, 0.5 * i).normalized())),
                             Eigen::Vector3d(0.1 * i, -0.2 / 3.0, 0.5 + i / 9.0));
    file.rig.cameras.push_back(c);
  }
  // {{count, mean, median, std, rms, max}, num_markers}
  file.locate["right"] = {{640, 0.25, 0.2, 0.1, 0.3, 1.7}, 160};
  CalibrationStats calib;
  calib.reprojection = {{1000, 0.18, 0.17, 0.05, 0.2, 0.6}, 0};
  calib.views_used = 20;
  file.calibration["top"] = calib;
  return file;
}

TEST(RigYaml, RoundTripKeepsOrderIntrinsicsPosesAndStatistics) {
  TempDir dir;
  const RigFile rig = SomeRig();
  WriteRigYaml(dir / "rig.yaml", rig);
  const RigFile read = ReadRigYaml(dir / "rig.yaml");
  EXPECT_EQ(read.frame, "box");
  ASSERT_EQ(read.rig.Names(), rig.rig.Names());
  for (std::size_t i = 0; i < rig.rig.cameras.size(); ++i) {
    EXPECT_EQ(read.rig.cameras[i].camera.model, rig.rig.cameras[i].camera.model);
    EXPECT_EQ(read.rig.cameras[i].camera.params, rig.rig.cameras[i].camera.params);
    ExpectSamePose(read.rig.cameras[i].cam_from_rig, rig.rig.cameras[i].cam_from_rig);
  }
  ASSERT_EQ(read.locate.size(), 1u);
  EXPECT_EQ(read.locate.at("right").mean_px, 0.25);
  EXPECT_EQ(read.locate.at("right").num_markers, 160);
  ASSERT_EQ(read.calibration.size(), 1u);
  EXPECT_EQ(read.calibration.at("top").views_used, 20);
  // Writing what was read gives the same file (matrices are stored exactly).
  WriteRigYaml(dir / "again.yaml", read);
  ReadRigYaml(dir / "again.yaml");
  EXPECT_EQ(ReadText(dir / "rig.yaml").size(), ReadText(dir / "again.yaml").size());
}

TEST(RigYaml, PlainFileStorageReadsNestedCameras) {
  TempDir dir;
  const RigFile rig = SomeRig();
  WriteRigYaml(dir / "rig.yaml", rig.rig);
  cv::FileStorage fs((dir / "rig.yaml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  const cv::FileNode left = fs["cameras"]["left"];
  cv::Mat k, pose;
  left["camera_matrix"] >> k;
  left["cam_from_box"] >> pose;
  EXPECT_EQ(k.at<double>(0, 0), rig.rig.cameras[0].camera.fx());
  ASSERT_EQ(pose.rows, 4);
  ASSERT_EQ(pose.cols, 4);
  const Eigen::Matrix4d expected = rig.rig.cameras[0].cam_from_rig.ToMatrix4();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(pose.at<double>(r, c), expected(r, c));
  }
  EXPECT_EQ(static_cast<int>(left["image_width"]), 1920);
}

TEST(RigYaml, BoardRigsUseTheirFrameName) {
  TempDir dir;
  RigFile rig = SomeRig();
  rig.frame = "ref";
  WriteRigYaml(dir / "rig.yaml", rig);
  EXPECT_NE(ReadText(dir / "rig.yaml").find("cam_from_ref:"), std::string::npos);
  EXPECT_EQ(ReadRigYaml(dir / "rig.yaml").frame, "ref");
}

TEST(RigYaml, BadFilesNameFileAndKey) {
  TempDir dir;
  const auto path = dir / "rig.yaml";
  WriteRigYaml(path, SomeRig());
  const std::string good = ReadText(path);
  const std::string p = path.string();

  std::string text = good;
  text.replace(text.find("top, front"), 10, "top, back");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadRigYaml(path); }), p + ": cameras.back: missing key");

  // A pose that is not rigid: scale the first row of cam_from_box of "left".
  RigFile bad = SomeRig();
  WriteRigYaml(path, bad);
  text = ReadText(path);
  const std::size_t at = text.find("data: [", text.find("cam_from_box:")) + 7;
  text.replace(at, text.find(',', at) - at, " 2.");
  WriteText(path, text);
  EXPECT_NE(
      ErrorMessage([&] { ReadRigYaml(path); })
          .find(p + ": cameras.left.cam_from_box: the upper-left 3x3 block is not a "
                    "rotation"),
      std::string::npos);

  text = good;
  text.replace(text.find("dt: d", text.find("cam_from_box:")), 5, "dt: q");
  WriteText(path, text);
  EXPECT_NE(ErrorMessage([&] {
              ReadRigYaml(path);
            }).find(p + ": cameras.left.cam_from_box: dt must be d (double)"),
            std::string::npos);
}

TEST(RigYaml, RefusesToWriteNaNPoses) {
  TempDir dir;
  RigFile rig = SomeRig();
  rig.rig.cameras[1].cam_from_rig.translation.y() =
      std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(
      ErrorMessage([&] { WriteRigYaml(dir / "rig.yaml", rig); }, ErrorKind::kInternal)
          .find("cam_from_box: refusing to write"),
      std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "rig.yaml"));
  rig = SomeRig();
  rig.rig.cameras[1].name = "left";
  EXPECT_NE(
      ErrorMessage([&] { WriteRigYaml(dir / "rig.yaml", rig); }, ErrorKind::kInternal)
          .find("camera 'left' appears twice"),
      std::string::npos);
}

}  // namespace
}  // namespace hoikit
