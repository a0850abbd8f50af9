// Every rig format: written and read back, the converted rig projects 10,000 random
// points to the same pixels as the original (1e-9 px); each reader on a hand-written
// file in its tool's documented layout; models a format cannot hold are refused and
// malformed files named with their field.
#include "hoikit/io/calibration/rig_formats.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

Camera MakeCamera(CameraModel model, double f, const std::vector<double>& distortion) {
  Camera c = Camera::Pinhole(model, 1280, 720, f, f * 1.001, 641.3, 358.9);
  c.SetDistortion(distortion);
  return c;
}

// Three cameras looking roughly along +z of the rig, the first not at the origin.
Rig MakeRig(CameraModel model, int cameras = 3) {
  std::vector<double> d;
  if (model == CameraModel::kOpenCV) d = {-0.12, 0.03, 4e-4, -2e-4, 0.0};
  if (model == CameraModel::kOpenCVRational) d = {-0.1, 0.02, 3e-4, -1e-4, 0.01, 0.002, 1e-3, 5e-4};
  if (model == CameraModel::kFisheye) d = {0.05, -0.01, 0.004, -0.001};
  Rig rig;
  for (int i = 0; i < cameras; ++i) {
    RigCamera c;
    c.name = "cam" + std::to_string(i) + (i == 1 ? "_left" : "");
    c.camera = MakeCamera(model, 900.0 + 40 * i, d);
    c.cam_from_rig = Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * (i + 1),
                                                                  Eigen::Vector3d(0.2, 1, 0.1).normalized())),
                             Eigen::Vector3d(-0.2 * i + 0.03, 0.01 * i, 0.02));
    rig.cameras.push_back(c);
  }
  return rig;
}

// Largest pixel difference over 10,000 random points seen by every camera, the points
// given in camera 0's frame (chained formats move the rig frame to camera 0).
double MaxPixelDifference(const Rig& a, const Rig& b) {
  EXPECT_EQ(a.cameras.size(), b.cameras.size());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-0.6, 0.6), z(1.0, 3.0);
  double worst = 0.0;
  int compared = 0;
  for (int k = 0; k < 10000; ++k) {
    const Eigen::Vector3d in_cam0(xy(rng), xy(rng), z(rng));
    const Eigen::Vector3d xa = a.cameras[0].cam_from_rig.Inverse() * in_cam0;
    const Eigen::Vector3d xb = b.cameras[0].cam_from_rig.Inverse() * in_cam0;
    for (std::size_t c = 0; c < a.cameras.size(); ++c) {
      const Eigen::Vector3d pa = a.cameras[c].cam_from_rig * xa;
      const Eigen::Vector3d pb = b.cameras[c].cam_from_rig * xb;
      if (pa.z() < 0.5) continue;
      worst = std::max(worst, (a.cameras[c].camera.ImgFromCam(pa) -
                               b.cameras[c].camera.ImgFromCam(pb)).norm());
      ++compared;
    }
  }
  EXPECT_GE(compared, 9000 * static_cast<int>(a.cameras.size()));
  return worst;
}

struct RigFormatCase {
  RigFormat format;
  CameraModel model;
  int cameras;
  const char* file;
};

class RigFormatRoundTrip : public ::testing::TestWithParam<RigFormatCase> {};

TEST_P(RigFormatRoundTrip, ProjectsTheSamePixels) {
  const RigFormatCase& c = GetParam();
  const testing::TempDir temp;
  const Rig rig = MakeRig(c.model, c.cameras);
  const fs::path path = temp.path() / c.file;
  WriteRigAs(path, rig, c.format);
  EXPECT_EQ(GuessRigFormat(path), c.format);
  const Rig back = ReadRigAs(path, c.format);
  ASSERT_EQ(back.cameras.size(), rig.cameras.size());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    EXPECT_EQ(back.cameras[i].camera.model, rig.cameras[i].camera.model);
    EXPECT_EQ(back.cameras[i].camera.width, 1280);
  }
  EXPECT_EQ(back.cameras[1].name, "cam1_left");
  const double worst = MaxPixelDifference(rig, back);
  std::printf("%s: largest pixel difference %.3g px\n", std::string(ToString(c.format)).c_str(),
              worst);
  EXPECT_LT(worst, 1e-9) << ToString(c.format);
}

INSTANTIATE_TEST_SUITE_P(
    Formats, RigFormatRoundTrip,
    ::testing::Values(RigFormatCase{RigFormat::kHoikit, CameraModel::kOpenCVRational, 3, "rig.yaml"},
                      RigFormatCase{RigFormat::kOpenCv, CameraModel::kOpenCVRational, 2, "stereo.yml"},
                      RigFormatCase{RigFormat::kOpenCv, CameraModel::kFisheye, 2, "stereo.yml"},
                      RigFormatCase{RigFormat::kKalibr, CameraModel::kOpenCV, 3, "camchain.yaml"},
                      RigFormatCase{RigFormat::kKalibr, CameraModel::kFisheye, 3, "camchain.yaml"},
                      RigFormatCase{RigFormat::kAnipose, CameraModel::kOpenCV, 3, "calibration.toml"},
                      RigFormatCase{RigFormat::kAnipose, CameraModel::kFisheye, 3, "calibration.toml"},
                      RigFormatCase{RigFormat::kMcCalib, CameraModel::kOpenCV, 3,
                           "calibrated_cameras_data.yml"},
                      RigFormatCase{RigFormat::kMcCalib, CameraModel::kFisheye, 3,
                           "calibrated_cameras_data.yml"},
                      RigFormatCase{RigFormat::kColmap, CameraModel::kOpenCV, 3, "sparse"},
                      RigFormatCase{RigFormat::kColmap, CameraModel::kOpenCVRational, 3, "sparse"},
                      RigFormatCase{RigFormat::kColmap, CameraModel::kFisheye, 3, "sparse"}));

class RigFormatFiles : public ::testing::Test {
 protected:
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path path = temp.path() / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
  }
  // Expects Error(kBadInput) naming `file` and `field`.
  static void ExpectBadInput(const std::function<void()>& read, const fs::path& file,
                             const std::string& field) {
    try {
      read();
      ADD_FAILURE() << "accepted " << file;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << e.message();
      EXPECT_NE(e.where().file.find(file.filename().string()), std::string::npos)
          << e.where().file;
      EXPECT_EQ(e.where().field, field) << e.message();
    }
  }
  testing::TempDir temp;
};

// The example chain of Kalibr's wiki ("Yaml formats"), its compact `- [..]` rows.
constexpr const char* kKalibrChain = R"(cam0:
  camera_model: pinhole
  intrinsics: [461.629, 460.152, 362.680, 246.049]
  distortion_model: radtan
  distortion_coeffs: [-0.27695497, 0.06712482, 0.00087538, 0.00011556]
  rostopic: /cam0/image_raw
  resolution: [752, 480]
cam1:
  camera_model: pinhole
  intrinsics: [460.252, 458.847, 371.502, 253.394]
  distortion_model: equidistant
  distortion_coeffs: [-0.0119, 0.0034, -0.0012, 0.0002]
  T_cn_cnm1:
  - [ 0.99998854, 0.00216014, 0.00427195,-0.11003785]
  - [-0.00221074, 0.99992702, 0.01187697, 0.00045364]
  - [-0.00424598,-0.01188627, 0.99992034,-0.00064398]
  - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [0]
  rostopic: /cam1/image_raw
  resolution: [752, 480]
)";

TEST_F(RigFormatFiles, ReadsKalibrsDocumentedChain) {
  const Rig rig = ReadRigAs(Write("camchain.yaml", kKalibrChain), RigFormat::kKalibr);
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.cameras[0].name, "cam0");
  EXPECT_EQ(rig.cameras[0].camera.width, 752);
  EXPECT_DOUBLE_EQ(rig.cameras[0].camera.fx(), 461.629);
  EXPECT_DOUBLE_EQ(rig.cameras[0].camera.params[6], 0.00087538);  // r1 = p1
  EXPECT_EQ(rig.cameras[1].camera.model, CameraModel::kFisheye);
  // T_cn_cnm1 = cam1_from_cam0, cam0 the rig frame.
  EXPECT_NEAR(rig.cameras[1].cam_from_rig.translation.x(), -0.11003785, 1e-12);
  const std::string unknown = std::string(kKalibrChain).replace(
      std::string(kKalibrChain).find("equidistant"), 11, "fov");
  const fs::path bad = Write("bad/camchain.yaml", unknown);
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kKalibr); }, bad, "cam1.distortion_model");
}

TEST_F(RigFormatFiles, ReadsColmapsDocumentedText) {
  // COLMAP's documentation examples (colmap.github.io/format.html), one image per camera.
  Write("sparse/cameras.txt",
        "# Camera list with one line of data per camera:\n"
        "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
        "# Number of cameras: 2\n"
        "1 SIMPLE_PINHOLE 3072 2304 2559.81 1536 1152\n"
        "2 OPENCV 3072 2304 2560.56 2560.56 1536 1152 -0.0059 0.0007 0.0001 -0.0002\n");
  Write("sparse/images.txt",
        "# Image list with two lines of data per image:\n"
        "1 0.851773 0.0165051 0.503764 -0.142941 -0.737434 1.02973 3.74354 1 P1180141.JPG\n"
        "2362.39 248.498 58396 1784.7 268.254 59027 1784.7 268.254 -1\n"
        "2 0.851773 0.0165051 0.503764 -0.142941 -0.737434 1.02973 3.74354 2 P1180142.JPG\n"
        "1190.83 663.957 23056 1258.77 640.354 59070\n");
  const Rig rig = ReadRigAs(temp.path() / "sparse", RigFormat::kColmap);
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.cameras[0].name, "P1180141");
  // COLMAP's principal point is 0.5 px further than OpenCV's.
  EXPECT_DOUBLE_EQ(rig.cameras[0].camera.cx(), 1535.5);
  EXPECT_DOUBLE_EQ(rig.cameras[1].camera.params[4], -0.0059);
  EXPECT_NEAR(rig.cameras[0].cam_from_rig.translation.z(), 3.74354, 1e-12);
  EXPECT_NEAR(rig.cameras[0].cam_from_rig.rotation.w(),
              0.851773 / Eigen::Vector4d(0.851773, 0.0165051, 0.503764, -0.142941).norm(), 1e-12);
  Write("bad/cameras.txt", "1 THIN_PRISM_FISHEYE 100 100 1 1 50 50 0 0 0 0 0 0 0 0\n");
  Write("bad/images.txt", "1 1 0 0 0 0 0 0 1 a.png\n\n");
  ExpectBadInput([&] { ReadRigAs(temp.path() / "bad", RigFormat::kColmap); },
                 temp.path() / "bad" / "cameras.txt", "MODEL");
}

TEST_F(RigFormatFiles, ReadsAniposesCalibrationToml) {
  // aniposelib's CameraGroup.dump layout (its trailing commas included).
  const fs::path path = Write("calibration.toml", R"([cam_0]
name = "A"
size = [ 1920, 1080,]
matrix = [ [ 1400.0, 0.0, 959.5,], [ 0.0, 1401.0, 539.5,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.2, 0.05, 0.0, 0.0, 0.0,]
rotation = [ 0.0, 0.0, 0.0,]
translation = [ 0.0, 0.0, 0.0,]

[cam_1]
name = "B"
size = [ 1920, 1080,]
matrix = [ [ 1390.0, 0.0, 955.0,], [ 0.0, 1391.0, 541.0,], [ 0.0, 0.0, 1.0,],]
distortions = [ -0.19, 0.04, 0.001, 0.0, 0.0,]
rotation = [ 0.0, 0.5235987755982988, 0.0,]
translation = [ -0.3, 0.0, 0.05,]

[metadata]
adjusted = true
error = 0.41
)");
  const Rig rig = ReadRigAs(path, RigFormat::kAnipose);
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.cameras[1].name, "B");
  EXPECT_DOUBLE_EQ(rig.cameras[1].camera.fy(), 1391.0);
  // Rodrigues (0, pi/6, 0): 30 degrees about y.
  EXPECT_NEAR(Eigen::AngleAxisd(rig.cameras[1].cam_from_rig.rotation).angle(), M_PI / 6, 1e-12);
  const fs::path bad = Write("bad/calibration.toml",
                             "[cam_0]\nname = \"A\"\nsize = [ 10, 10,]\n"
                             "matrix = [ [ 1.0, 0.0, 5.0,], [ 0.0, 1.0, 5.0,], [ 0.0, 0.0, 1.0,],]\n"
                             "distortions = [ 0.1, 0.2,]\nrotation = [ 0.0, 0.0, 0.0,]\n"
                             "translation = [ 0.0, 0.0, 0.0,]\n");
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kAnipose); }, bad, "cam_0.distortions");
}

TEST_F(RigFormatFiles, ReadsMcCalibsCameraData) {
  const std::string camera0 = R"(camera_0:
   camera_matrix: !!opencv-matrix
      rows: 3
      cols: 3
      dt: d
      data: [ 1000., 0., 640., 0., 1001., 360., 0., 0., 1. ]
   distortion_vector: !!opencv-matrix
      rows: 1
      cols: 5
      dt: d
      data: [ -0.1, 0.01, 0., 0., 0. ]
   distortion_type: 0
   camera_group: 0
   img_width: 1280
   img_height: 720
   camera_pose_matrix: !!opencv-matrix
      rows: 4
      cols: 4
      dt: d
      data: [ 1., 0., 0., 0.25, 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]
)";
  const fs::path path =
      Write("calibrated_cameras_data.yml", "%YAML:1.0\n---\nnb_camera: 1\n" + camera0);
  const Rig rig = ReadRigAs(path, RigFormat::kMcCalib);
  ASSERT_EQ(rig.cameras.size(), 1u);
  EXPECT_EQ(rig.cameras[0].name, "camera_0");
  // camera_pose_matrix is ref_from_cam: the camera 0.25 m along the reference's x.
  EXPECT_NEAR(rig.cameras[0].cam_from_rig.translation.x(), -0.25, 1e-12);
  const fs::path missing =
      Write("bad/calibrated_cameras_data.yml", "%YAML:1.0\n---\nnb_camera: 2\n" + camera0);
  ExpectBadInput([&] { ReadRigAs(missing, RigFormat::kMcCalib); }, missing, "camera_1");
}

TEST_F(RigFormatFiles, ReadsOpenCvStereoFiles) {
  const fs::path path = Write("stereo.yml", R"(%YAML:1.0
---
image_width: 640
image_height: 480
M1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 530., 0., 320., 0., 531., 240., 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.26, 0.1, 0., 0., 0. ]
M2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 532., 0., 321., 0., 533., 241., 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.27, 0.11, 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -0.0333, 0., 0. ]
)");
  const Rig rig = ReadRigAs(path, RigFormat::kOpenCv);
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_DOUBLE_EQ(rig.cameras[1].camera.cx(), 321.0);
  EXPECT_DOUBLE_EQ(rig.cameras[1].cam_from_rig.translation.x(), -0.0333);
}

// Every format's foreign file with a camera missing and with a distortion (or camera)
// model hoikit does not know: Error(kBadInput) naming the file and the field, for
// the cases the documented-layout tests above do not already cover.
TEST_F(RigFormatFiles, MissingCamerasAndUnknownModelsNameFileAndField) {
  const auto edit = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  // Kalibr: cam1 without its T_cn_cnm1 (the chain to cam0 missing); an omni camera.
  const std::string chain = kKalibrChain;
  const std::size_t t_begin = chain.find("  T_cn_cnm1:"), t_end = chain.find("  cam_overlaps");
  fs::path bad = Write("k1/camchain.yaml", std::string(chain).erase(t_begin, t_end - t_begin));
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kKalibr); }, bad, "cam1.T_cn_cnm1");
  bad = Write("k2/camchain.yaml", edit(chain, "camera_model: pinhole", "camera_model: omni"));
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kKalibr); }, bad, "cam0.camera_model");
  // aniposelib: a camera table without its matrix.
  bad = Write("a/calibration.toml",
              "[cam_0]\nname = \"A\"\nsize = [ 10, 10,]\n"
              "distortions = [ 0.1, 0.2, 0.0, 0.0, 0.0,]\nrotation = [ 0.0, 0.0, 0.0,]\n"
              "translation = [ 0.0, 0.0, 0.0,]\n");
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kAnipose); }, bad, "cam_0.matrix");
  // MC-Calib: a distortion_type it does not define.
  bad = Write("m/calibrated_cameras_data.yml",
              "%YAML:1.0\n---\nnb_camera: 1\ncamera_0:\n   distortion_type: 4\n");
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kMcCalib); }, bad, "camera_0.distortion_type");
  // OpenCV stereo: the second camera's matrix missing; an unknown distortion_model.
  const std::string stereo =
      "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
      "M1: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 530., 0., 320., 0., 531., 240., 0., 0., 1. ]\n"
      "D1: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
      "   data: [ -0.26, 0.1, 0., 0., 0. ]\n";
  bad = Write("o1/stereo.yml", stereo);
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kOpenCv); }, bad, "M2");
  bad = Write("o2/stereo.yml", stereo + "distortion_model: rational_polynomial\n");
  ExpectBadInput([&] { ReadRigAs(bad, RigFormat::kOpenCv); }, bad, "distortion_model");
  // COLMAP: an image of a camera cameras.txt does not list.
  Write("c/cameras.txt", "1 PINHOLE 100 100 90 90 50 50\n");
  Write("c/images.txt", "1 1 0 0 0 0 0 0 2 a.png\n\n");
  ExpectBadInput([&] { ReadRigAs(temp.path() / "c", RigFormat::kColmap); },
                 temp.path() / "c" / "images.txt", "CAMERA_ID");
}

TEST(RigFormats, ModelsAFormatCannotHoldAreRefused) {
  const testing::TempDir temp;
  const Rig rational = MakeRig(CameraModel::kOpenCVRational);
  for (const auto& [format, file] :
       {std::pair{RigFormat::kKalibr, "camchain.yaml"}, std::pair{RigFormat::kAnipose, "c.toml"},
        std::pair{RigFormat::kMcCalib, "calibrated_cameras_data.yml"}}) {
    try {
      WriteRigAs(temp.path() / file, rational, format);
      ADD_FAILURE() << ToString(format) << " took the rational model";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage);
      EXPECT_NE(e.message().find("cam0"), std::string::npos) << e.message();
    }
  }
  Rig k3 = MakeRig(CameraModel::kOpenCV);
  k3.cameras[0].camera.params[8] = 0.01;
  EXPECT_THROW(WriteRigAs(temp.path() / "camchain.yaml", k3, RigFormat::kKalibr), Error);
  EXPECT_THROW(WriteRigAs(temp.path() / "s.yml", MakeRig(CameraModel::kOpenCV, 3),
                          RigFormat::kOpenCv),
               Error);
}

}  // namespace
}  // namespace hoikit
