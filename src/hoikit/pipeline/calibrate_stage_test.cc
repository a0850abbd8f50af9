#include "hoikit/pipeline/calibrate_stage.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

constexpr int kPxPerSquare = 40;

// A pinhole view of a chessboard with cols x rows inner corners, rendered exactly
// through the plane's homography (OpenCV pixel centres), then slightly blurred.
cv::Mat RenderBoard(const Chessboard& board, const Eigen::Matrix3d& k,
                    const Rigid3d& cam_from_board) {
  const int squares_x = board.cols + 1, squares_y = board.rows + 1;
  cv::Mat texture((squares_y + 2) * kPxPerSquare, (squares_x + 2) * kPxPerSquare, CV_8U,
                  cv::Scalar(230));
  for (int r = 0; r < squares_y; ++r) {
    for (int c = 0; c < squares_x; ++c) {
      if ((r + c) % 2 == 0) {
        cv::rectangle(texture,
                      cv::Rect((c + 1) * kPxPerSquare, (r + 1) * kPxPerSquare,
                               kPxPerSquare, kPxPerSquare),
                      cv::Scalar(25), cv::FILLED);
      }
    }
  }
  // Texture pixel (u, v) -> board point: the first inner corner lies between texture
  // pixels 2 * kPxPerSquare - 1 and 2 * kPxPerSquare, i.e. at u = 2 * kPxPerSquare - 0.5.
  const double p = board.square_m / kPxPerSquare, o = 2 * kPxPerSquare - 0.5;
  Eigen::Matrix3d board_from_texture;
  board_from_texture << p, 0, -o * p, 0, p, -o * p, 0, 0, 1;
  const Eigen::Matrix3d r = cam_from_board.RotationMatrix();
  Eigen::Matrix3d rt;
  rt << r.col(0), r.col(1), cam_from_board.translation;
  const Eigen::Matrix3d h = k * rt * board_from_texture;
  cv::Mat hm(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) hm.at<double>(i, j) = h(i, j);
  }
  cv::Mat image;
  cv::warpPerspective(texture, image, hm, cv::Size(640, 480), cv::INTER_AREA,
                      cv::BORDER_CONSTANT, cv::Scalar(128));
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.7);
  return image;
}

class CalibrateStageTest : public ::testing::Test {
 protected:
  // `n` views of board_ in folder `name`, at varied tilts and positions.
  std::vector<fs::path> WriteViews(const std::string& name, int n) {
    Eigen::Matrix3d k;
    k << 600, 0, 319.5, 0, 600, 239.5, 0, 0, 1;
    const fs::path folder = dir_ / name;
    fs::create_directories(folder);
    std::vector<fs::path> paths;
    const Eigen::Vector3d centre((board_.cols - 1) * board_.square_m / 2,
                                 (board_.rows - 1) * board_.square_m / 2, 0);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      const Eigen::Matrix3d r =
          (Eigen::AngleAxisd(0.45 * std::cos(a), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(0.45 * std::sin(a), Eigen::Vector3d::UnitX()) *
           Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitZ()))
              .toRotationMatrix();
      const Eigen::Vector3d at(0.08 * std::cos(a), 0.05 * std::sin(a), 0.45 + 0.02 * i);
      char file[16];
      std::snprintf(file, sizeof(file), "%03d.png", i);
      paths.push_back(folder / file);
      cv::imwrite(paths.back().string(),
                  RenderBoard(board_, k, Rigid3d(r, at - r * centre)));
    }
    return paths;
  }

  Chessboard board_{7, 5, 0.03};
  const testing::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_F(CalibrateStageTest, CorruptImagesAreNamedAndSkipped) {
  std::vector<fs::path> images = WriteViews("cam", 8);
  // A truncated PNG and a file that is not an image at all.
  std::ifstream in(images[0], std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir_ / "cam" / "100_truncated.png", std::ios::binary)
      << bytes.substr(0, bytes.size() / 3);
  std::ofstream(dir_ / "cam" / "101_junk.png") << "not a png";
  images = ListImages(dir_ / "cam");
  ASSERT_EQ(images.size(), 10u);
  const CameraCalibrationResult result = CalibrateCameraImages("cam", images, board_, {});
  ASSERT_TRUE(result.ok) << result.failure;
  ASSERT_EQ(result.unreadable.size(), 2u);
  EXPECT_NE(result.unreadable[0].find("100_truncated.png"), std::string::npos);
  EXPECT_NE(result.unreadable[1].find("101_junk.png"), std::string::npos);
  EXPECT_EQ(result.intrinsics.views_used, 8);
  EXPECT_NEAR(result.intrinsics.camera.fx(), 600.0, 3.0);
  EXPECT_LT(result.intrinsics.stats.rms_px, 0.2);
}

TEST_F(CalibrateStageTest, CameraWithTooFewViewsFailsAlone) {
  const std::vector<fs::path> good = WriteViews("good", 8);
  const std::vector<fs::path> few = WriteViews("few", 3);
  const CalibrateSummary summary =
      CalibrateCameras({{"good", good}, {"few", few}}, board_, {});
  ASSERT_EQ(summary.cameras.size(), 2u);
  EXPECT_TRUE(summary.cameras[0].ok);
  EXPECT_FALSE(summary.cameras[1].ok);
  EXPECT_NE(summary.cameras[1].failure.find("at least 5"), std::string::npos)
      << summary.cameras[1].failure;
  EXPECT_EQ(summary.NumFailed(), 1);
}

TEST_F(CalibrateStageTest, WrongBoardSizeGivesAHint) {
  const std::vector<fs::path> images = WriteViews("cam", 5);
  const Chessboard wrong{8, 6, 0.03};
  const CameraCalibrationResult result = CalibrateCameraImages("cam", images, wrong, {});
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.failure.find("not found in any"), std::string::npos) << result.failure;
  EXPECT_NE(result.hint.find("wrong COLSxROWS"), std::string::npos) << result.hint;
  EXPECT_NE(result.hint.find("7x5"), std::string::npos) << result.hint;
}

}  // namespace
}  // namespace hoikit
