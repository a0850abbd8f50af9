// Calibration on real images: OpenCV's stereo sample (Debian package opencv-doc, which
// scripts/setup.sh installs): 13 moments of a 9x6 chessboard (25 mm squares) seen by
// a 640x480 stereo pair, left01..14.jpg and right01..14.jpg (no 10).
//
// There is no ground truth for real images, so hoikit is held against another tool
// on the same data: OpenCV's calibrateCamera and stereoCalibrate, given hoikit's own
// detected corners, must agree with hoikit's intrinsics and shared-board extrinsics
// (same corners, so any difference is the solvers'); and hoikit's corners must fit
// their model at least as well as the corners of OpenCV's own stereo_calib sample
// recipe (cornerSubPix with an 11 px half-window), which leaves 0.41 / 0.46 px RMS.
//
// Set HOIKIT_OPENCV_SAMPLES to another folder holding the same files; without the
// images the test is skipped and says so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/geometry/rotation.h"
#include "hoikit/pipeline/board_rig_stage.h"
#include "hoikit/pipeline/calibrate_stage.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

constexpr const char* kMoments[] = {"01", "02", "03", "04", "05", "06", "07",
                                    "08", "09", "11", "12", "13", "14"};

fs::path SampleFolder() {
  const char* env = std::getenv("HOIKIT_OPENCV_SAMPLES");
  return env ? fs::path(env) : fs::path("/usr/share/doc/opencv-doc/examples/data");
}

// The sample's images as two camera folders, keeping their names: the views are
// paired by the number in the names (pipeline/moment_names.h).
std::vector<std::pair<std::string, std::vector<fs::path>>> StereoFolders(
    const fs::path& root) {
  std::vector<std::pair<std::string, std::vector<fs::path>>> cameras;
  for (const std::string side : {"left", "right"}) {
    fs::create_directories(root / side);
    for (const char* moment : kMoments) {
      fs::copy_file(SampleFolder() / (side + moment + ".jpg"),
                    root / side / (side + moment + ".jpg"),
                    fs::copy_options::overwrite_existing);
    }
    cameras.emplace_back(side, ListImages(root / side));
  }
  return cameras;
}

struct OpenCvCalibration {
  cv::Mat camera_matrix, distortion;
  double rms_px = 0.0;
};

class RealStereoImages : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(SampleFolder() / "left01.jpg")) {
      GTEST_SKIP() << "OpenCV's sample images are not in " << SampleFolder()
                   << " (install the Debian package opencv-doc, or set "
                      "HOIKIT_OPENCV_SAMPLES)";
    }
    root_.emplace("real_images");
    summary_ = CalibrateCameras(StereoFolders(root_->path()), board_, CalibrateOptions{});
  }

  // Object and image points of one camera's detected views, in OpenCV's types.
  void OpenCvPoints(const CameraCalibrationResult& camera,
                    std::vector<std::vector<cv::Point3f>>* object,
                    std::vector<std::vector<cv::Point2f>>* image) const {
    for (const std::vector<Eigen::Vector2d>& corners : camera.corners) {
      ASSERT_FALSE(corners.empty());
      std::vector<cv::Point3f> o;
      std::vector<cv::Point2f> p;
      for (std::size_t i = 0; i < corners.size(); ++i) {
        const Eigen::Vector3d x = board_.CornerInBoard(static_cast<int>(i));
        o.emplace_back(x.x(), x.y(), x.z());
        p.emplace_back(corners[i].x(), corners[i].y());
      }
      object->push_back(o);
      image->push_back(p);
    }
  }

  OpenCvCalibration CalibrateWithOpenCv(const CameraCalibrationResult& camera) const {
    std::vector<std::vector<cv::Point3f>> object;
    std::vector<std::vector<cv::Point2f>> image;
    OpenCvPoints(camera, &object, &image);
    OpenCvCalibration out;
    std::vector<cv::Mat> rvecs, tvecs;
    out.rms_px = cv::calibrateCamera(object, image, cv::Size(640, 480), out.camera_matrix,
                                     out.distortion, rvecs, tvecs);
    return out;
  }

  const Chessboard board_ = Chessboard::Parse("chessboard:9x6:0.025");
  std::optional<testing::TempDir> root_;  // created once the samples are found
  CalibrateSummary summary_;
};

TEST_F(RealStereoImages, IntrinsicsAgreeWithOpenCvOnTheSameCorners) {
  ASSERT_EQ(summary_.cameras.size(), 2u);
  for (const CameraCalibrationResult& camera : summary_.cameras) {
    SCOPED_TRACE(camera.name);
    ASSERT_TRUE(camera.ok) << camera.failure;
    EXPECT_EQ(camera.intrinsics.views_used, 13);
    EXPECT_TRUE(camera.board_not_found.empty());
    // The sample recipe's corners leave 0.41 / 0.46 px; hoikit's scale-aware window
    // must do clearly better on the same images.
    EXPECT_LT(camera.intrinsics.stats.rms_px, 0.25);

    const OpenCvCalibration reference = CalibrateWithOpenCv(camera);
    const Camera& hoikit = camera.intrinsics.camera;
    // Same corners, same model, no outliers (so hoikit's Huber loss is quadratic
    // throughout): the two least-squares optima must coincide (measured: to 1e-4 px),
    // far inside OpenCV's own 1-sigma on these views (~1.4 px for f, ~1.5 px for c).
    EXPECT_NEAR(hoikit.fx(), reference.camera_matrix.at<double>(0, 0), 0.02);
    EXPECT_NEAR(hoikit.fy(), reference.camera_matrix.at<double>(1, 1), 0.02);
    EXPECT_NEAR(hoikit.cx(), reference.camera_matrix.at<double>(0, 2), 0.02);
    EXPECT_NEAR(hoikit.cy(), reference.camera_matrix.at<double>(1, 2), 0.02);
    EXPECT_NEAR(camera.intrinsics.stats.rms_px, reference.rms_px, 1e-3);
  }
}

TEST_F(RealStereoImages, SharedBoardExtrinsicsAgreeWithOpenCvStereoCalibrate) {
  ASSERT_EQ(summary_.cameras.size(), 2u);
  ASSERT_TRUE(summary_.cameras[0].ok && summary_.cameras[1].ok);
  const BoardRigStageResult rig = CalibrateRigFromBoard(summary_, board_, {});
  ASSERT_TRUE(rig.ok) << rig.failure;
  EXPECT_EQ(rig.moments_matched_by, MomentMatch::kNumberInName);
  ASSERT_EQ(rig.rig.cameras.size(), 2u);
  const BoardRigCameraResult& right = rig.rig.cameras[1];
  ASSERT_TRUE(right.connected);
  EXPECT_EQ(right.shared_views, 13);

  // OpenCV: each camera calibrated alone, then stereoCalibrate refining everything.
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> left_points, right_points;
  OpenCvPoints(summary_.cameras[0], &object, &left_points);
  std::vector<std::vector<cv::Point3f>> object_right;
  OpenCvPoints(summary_.cameras[1], &object_right, &right_points);
  OpenCvCalibration left_cv = CalibrateWithOpenCv(summary_.cameras[0]);
  OpenCvCalibration right_cv = CalibrateWithOpenCv(summary_.cameras[1]);
  cv::Mat r, t, e, f;
  cv::stereoCalibrate(object, left_points, right_points, left_cv.camera_matrix,
                      left_cv.distortion, right_cv.camera_matrix, right_cv.distortion,
                      cv::Size(640, 480), r, t, e, f, 0);
  Eigen::Matrix3d right_from_left_rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) right_from_left_rotation(i, j) = r.at<double>(i, j);
  }
  const Eigen::Vector3d right_from_left_translation(t.at<double>(0), t.at<double>(1),
                                                    t.at<double>(2));
  // The pair's baseline is ~83 mm. Both adjust intrinsics, extrinsics and board poses
  // by least squares (hoikit with a Huber loss) on the same corners: measured to agree
  // to 1 um and 1e-5 deg.
  const Rigid3d& right_from_left = right.cam_from_ref;
  EXPECT_NEAR(right.baseline_m, right_from_left_translation.norm(), 0.01e-3);
  EXPECT_LT((right_from_left.translation - right_from_left_translation).norm(), 0.01e-3);
  const double rotation_difference_deg =
      RotationAngle(right_from_left.rotation.toRotationMatrix() *
                    right_from_left_rotation.transpose()) *
      180.0 / M_PI;
  EXPECT_LT(rotation_difference_deg, 0.002);
}

}  // namespace
}  // namespace hoikit
