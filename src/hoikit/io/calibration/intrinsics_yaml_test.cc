#include "hoikit/io/calibration/intrinsics_yaml.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

// Values with all 53 mantissa bits in use, so a lossy writer would show.
Camera AwkwardCamera(CameraModel model) {
  Camera c = Camera::Pinhole(model, 1920, 1080, 1000.0 / 3.0 * 4.1, 1234.5678901234567,
                             959.5 + 1.0 / 7.0, 539.5 - 1.0 / 11.0);
  std::vector<double> d(NumParams(model) - 4);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = std::pow(-0.3, i + 1) / 3.0 + 1e-17;
  c.SetDistortion(d);
  return c;
}

CalibrationStats SomeStats() {
  CalibrationStats s;
  // {{count, mean, median, std, rms, max}, num_markers}
  s.reprojection = {{1296, 0.05, 0.04, 0.01 / 7.0, 0.2 / 3.0, 0.9}, 0};
  s.views_used = 2;
  s.views_rejected = 1;
  s.coverage = 0.8125;
  s.views = {{"000.png", true, 0.1 / 3.0, 54, ""},
             {"001.png", true, 0.07, 54, ""},
             {"002.png", false, 0.0, 0, "board not found"}};
  return s;
}

TEST(IntrinsicsYaml, RoundTripIsBitExactForEveryModel) {
  TempDir dir;
  for (CameraModel model :
       {CameraModel::kOpenCV, CameraModel::kOpenCVRational, CameraModel::kFisheye}) {
    const Camera camera = AwkwardCamera(model);
    const CalibrationStats stats = SomeStats();
    const auto path = dir / (std::string(CameraModelName(model)) + ".yaml");
    WriteIntrinsicsYaml(path, camera, &stats);
    const Intrinsics read = ReadIntrinsicsYaml(path);
    EXPECT_EQ(read.camera.model, model);
    EXPECT_EQ(read.camera.width, 1920);
    EXPECT_EQ(read.camera.height, 1080);
    EXPECT_EQ(read.camera.params, camera.params);  // exact ==
    ASSERT_TRUE(read.stats.has_value());
    EXPECT_EQ(read.stats->reprojection.rms_px, stats.reprojection.rms_px);
    EXPECT_EQ(read.stats->reprojection.std_px, stats.reprojection.std_px);
    EXPECT_EQ(read.stats->reprojection.count, 1296);
    EXPECT_EQ(read.stats->views_used, 2);
    EXPECT_EQ(read.stats->views_rejected, 1);
    EXPECT_EQ(read.stats->coverage, 0.8125);
    ASSERT_EQ(read.stats->views.size(), 3u);
    EXPECT_EQ(read.stats->views[0].rms_px, stats.views[0].rms_px);
    EXPECT_EQ(read.stats->views[2].used, false);
    EXPECT_EQ(read.stats->views[2].reject_reason, "board not found");
  }
}

// A symmetric positive definite n x n matrix with awkward values.
Eigen::MatrixXd AwkwardCovariance(int n) {
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(i, j) = std::sin(1.0 + i + 7.0 * j) / 3.0;
  }
  return a * a.transpose() + Eigen::MatrixXd::Identity(n, n) * 1e-3;
}

TEST(IntrinsicsYaml, ParameterCovarianceRoundTripsAndOlderFilesHaveNone) {
  TempDir dir;
  for (CameraModel model :
       {CameraModel::kOpenCV, CameraModel::kOpenCVRational, CameraModel::kFisheye}) {
    const Camera camera = AwkwardCamera(model);
    const CalibrationStats stats = SomeStats();
    const Eigen::MatrixXd covariance = AwkwardCovariance(NumParams(model));
    const auto path = dir / (std::string(CameraModelName(model)) + ".yaml");
    WriteIntrinsicsYaml(path, camera, &stats, &covariance);
    const Intrinsics read = ReadIntrinsicsYaml(path);
    ASSERT_EQ(read.params_covariance.rows(), NumParams(model));
    EXPECT_TRUE(read.params_covariance == covariance);  // exact ==
    EXPECT_EQ(read.camera.params, camera.params);
    WriteIntrinsicsYaml(path, camera, &stats);  // as before the key existed
    EXPECT_EQ(ReadIntrinsicsYaml(path).params_covariance.size(), 0);
  }
}

TEST(IntrinsicsYaml, BadParameterCovarianceIsNamed) {
  TempDir dir;
  const auto path = dir / "cov.yaml";
  const Camera camera = AwkwardCamera(CameraModel::kOpenCV);
  Eigen::MatrixXd covariance = AwkwardCovariance(9);
  covariance(0, 8) += 1e-3;  // not symmetric
  WriteIntrinsicsYaml(path, camera, nullptr, &covariance);
  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
            path.string() + ": parameter_covariance: not symmetric");

  const Eigen::MatrixXd small = AwkwardCovariance(5);
  EXPECT_EQ(ErrorMessage([&] { WriteIntrinsicsYaml(path, camera, nullptr, &small); },
                         ErrorKind::kInternal),
            path.string() +
                ": parameter_covariance: refusing to write a parameter covariance that "
                "is not 9 x 9 and finite");

  // An older file with a hand-added key of the wrong size.
  WriteIntrinsicsYaml(path, camera);
  {
    std::ofstream out(path, std::ios::app);
    out << "parameter_covariance: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n"
           "   data: [ 1., 0., 0., 1. ]\n";
  }
  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
            path.string() + ": parameter_covariance: expected a 9x9 matrix, found 2x2");
}

TEST(IntrinsicsYaml, WithoutStatsThereAreNone) {
  TempDir dir;
  WriteIntrinsicsYaml(dir / "gt.yaml", AwkwardCamera(CameraModel::kOpenCV));
  EXPECT_FALSE(ReadIntrinsicsYaml(dir / "gt.yaml").stats.has_value());
}

TEST(IntrinsicsYaml, PlainFileStorageReadsTheOpenCVSampleKeys) {
  TempDir dir;
  const Camera camera = AwkwardCamera(CameraModel::kOpenCV);
  const CalibrationStats stats = SomeStats();
  WriteIntrinsicsYaml(dir / "cam.yaml", camera, &stats);
  // What OpenCV's calibration sample and ArUco samples do.
  cv::FileStorage fs((dir / "cam.yaml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 1920);
  EXPECT_EQ(static_cast<int>(fs["image_height"]), 1080);
  cv::Mat k, d;
  fs["camera_matrix"] >> k;
  fs["distortion_coefficients"] >> d;
  ASSERT_EQ(k.rows, 3);
  ASSERT_EQ(k.cols, 3);
  ASSERT_EQ(k.type(), CV_64F);
  EXPECT_EQ(k.at<double>(0, 0), camera.fx());
  EXPECT_EQ(k.at<double>(1, 1), camera.fy());
  EXPECT_EQ(k.at<double>(0, 2), camera.cx());
  EXPECT_EQ(k.at<double>(1, 2), camera.cy());
  EXPECT_EQ(k.at<double>(2, 2), 1.0);
  ASSERT_EQ(d.total(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(d.at<double>(i), camera.params[4 + i]);
  EXPECT_EQ(static_cast<double>(fs["avg_reprojection_error"]), stats.reprojection.rms_px);
  EXPECT_EQ(static_cast<int>(fs["nr_of_frames"]), 2);
  EXPECT_EQ(static_cast<std::string>(fs["camera_model"]), "opencv");
  EXPECT_EQ(static_cast<int>(fs["fisheye_model"]), 0);
}

constexpr const char* kGoodMatrix =
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 1000., 0., 959.5, 0., 1000., 539.5, 0., 0., 1. ]\n";

std::string File(const std::string& model, const std::string& dist,
                 const std::string& matrix = kGoodMatrix) {
  return "%YAML:1.0\n---\nimage_width: 1920\nimage_height: 1080\n" + model + matrix +
         "distortion_coefficients: !!opencv-matrix\n   rows: " + dist + "\n";
}

TEST(IntrinsicsYaml, ReadsAFileOfOpenCVsSampleWithoutCameraModel) {
  TempDir dir;
  const auto path = dir / "sample.yaml";
  WriteText(path,
            File("", "1\n   cols: 4\n   dt: d\n   data: [ -0.1, 0.01, 0.001, 0.002 ]") +
                "avg_reprojection_error: 0.25\n");
  const Intrinsics read = ReadIntrinsicsYaml(path);
  EXPECT_EQ(read.camera.model, CameraModel::kOpenCV);
  EXPECT_EQ(read.camera.params, (std::vector<double>{1000, 1000, 959.5, 539.5, -0.1, 0.01,
                                                     0.001, 0.002, 0.0}));
  ASSERT_TRUE(read.stats.has_value());
  EXPECT_EQ(read.stats->reprojection.rms_px, 0.25);
}

TEST(IntrinsicsYaml, BadFilesNameFileAndKey) {
  TempDir dir;
  const auto path = dir / "bad.yaml";
  const std::string p = path.string();
  const std::string five = "5\n   cols: 1\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]";

  WriteText(path, File("camera_model: fisheye\n", five));
  EXPECT_EQ(
      ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
      p + ": distortion_coefficients: camera model fisheye needs 4 coefficients, "
          "found 5 (hint: camera_model is one of opencv (5 coefficients k1 k2 p1 p2 "
          "k3), opencv_rational (8) or fisheye (4))");

  WriteText(path, File("camera_model: pinhole\n", five));
  EXPECT_NE(ErrorMessage([&] {
              ReadIntrinsicsYaml(path);
            }).find(p + ": camera_model: unknown camera model 'pinhole'"),
            std::string::npos);

  WriteText(path, File("", "5\n   cols: 1\n   dt: d\n   data: [ 0., .Nan, 0., 0., 0. ]"));
  EXPECT_EQ(
      ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
      p + ": distortion_coefficients.data: value 1 (row 1, column 0) is not finite");

  WriteText(path, File("", "5\n   cols: 1\n   dt: d\n   data: [ 0., 0., 0., 0. ]"));
  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
            p + ": distortion_coefficients.data: expected 5 values (5x1), found 4");

  WriteText(path,
            File("", five,
                 "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                 "   data: [ 1000., 2., 959.5, 0., 1000., 539.5, 0., 0., 1. ]\n"));
  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
            p + ": camera_matrix: non-zero skew (row 0, column 1) is not supported");

  WriteText(path,
            File("", five,
                 "camera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 3\n   dt: d\n"
                 "   data: [ 1000., 0., 959.5, 0., 1000., 539.5 ]\n"));
  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
            p + ": camera_matrix: expected a 3x3 matrix, found 2x3");

  WriteText(path, "%YAML:1.0\n---\nimage_width: 1920\n" + std::string(kGoodMatrix));
  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
            p + ": image_height: missing key");

  WriteText(path, "%YAML:1.0\n---\nimage_width: wide\n");
  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(path); }),
            p + ": image_width: expected an integer, found a string");

  WriteText(path, "%YAML:1.0\n---\nimage_width: [ 1\n");
  EXPECT_NE(ErrorMessage([&] {
              ReadIntrinsicsYaml(path);
            }).find(p + ": not a valid OpenCV YAML file"),
            std::string::npos);

  EXPECT_EQ(ErrorMessage([&] { ReadIntrinsicsYaml(dir / "missing.yaml"); },
                         ErrorKind::kBadInput),
            (dir / "missing.yaml").string() + ": no such file (hint: check the path)");
}

TEST(IntrinsicsYaml, RefusesToWriteNonFiniteValues) {
  TempDir dir;
  Camera camera = AwkwardCamera(CameraModel::kOpenCV);
  camera.params[5] = std::numeric_limits<double>::quiet_NaN();
  const auto path = dir / "nan.yaml";
  EXPECT_NE(ErrorMessage([&] { WriteIntrinsicsYaml(path, camera); }, ErrorKind::kInternal)
                .find("refusing to write an invalid camera"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));

  camera = AwkwardCamera(CameraModel::kOpenCV);
  CalibrationStats stats = SomeStats();
  stats.reprojection.mean_px = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ErrorMessage([&] { WriteIntrinsicsYaml(path, camera, &stats); },
                         ErrorKind::kInternal),
            path.string() + ": mean_px: refusing to write a non-finite value");
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace hoikit
