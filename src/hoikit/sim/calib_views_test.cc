// The chessboard views: OpenCV's detector finds the board in >= 90 % of them, with
// corners within 0.3 px RMS of the truth, and the views reach the image edges (the
// distortion of a wide-angle lens is only determined by corners near its border).
#include "hoikit/sim/calib_views.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/render.h"
#include "hoikit/sim/visible_corners.h"
#include "hoikit/sim/wide_camera.h"

namespace hoikit {
namespace {

// Squared error of detected corners against the truth, trying both orders (OpenCV
// may start from either end of a board whose corner grid is symmetric).
double BestSumSquared(const std::vector<cv::Point2f>& detected,
                      const std::vector<Eigen::Vector2d>& truth) {
  double forward = 0, backward = 0;
  const std::size_t n = truth.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d(detected[i].x, detected[i].y);
    forward += (d - truth[i]).squaredNorm();
    backward += (d - truth[n - 1 - i]).squaredNorm();
  }
  return std::min(forward, backward);
}

TEST(CalibViews, ChessboardDetectorFindsTheBoardAtItsTruePosition) {
  WideCameraOptions lens;
  lens.width = 960;
  lens.height = 540;
  CalibViewsOptions options;
  options.views = 9;  // one per zone: centre, four edges, four corners
  int found = 0, total = 0, corners = 0;
  double sum_sq = 0;
  Eigen::Vector2d reach_min(1e9, 1e9), reach_max(-1e9, -1e9);
  for (int cam = 0; cam < 2; ++cam) {
    const Camera camera = MakeWideCamera(lens, 1, cam);
    const CameraRays rays = PrecomputeCameraRays(camera, {}, 1);
    const std::vector<Rigid3d> poses =
        MakeCalibBoardPoses(camera, rays.valid_radius, options, 1, cam);
    ASSERT_EQ(poses.size(), 9u);
    for (std::size_t v = 0; v < poses.size(); ++v) {
      const Scene scene = MakeCalibScene(options, poses[v]);
      const cv::Mat image = RenderImage(scene, rays, Rigid3d(), RenderOptions(), 7 + v);
      if (std::getenv("HOIKIT_SIM_DUMP") != nullptr) {
        cv::imwrite(
            "/tmp/calib_" + std::to_string(cam) + "_" + std::to_string(v) + ".png",
            image);
      }
      std::vector<Eigen::Vector2d> truth;
      for (int i = 0; i < options.board.NumCorners(); ++i) {
        Eigen::Vector2d px;
        ASSERT_TRUE(IsPointVisible(scene, Rigid3d(), camera, rays.valid_radius,
                                   poses[v] * options.board.CornerInBoard(i),
                                   -poses[v].RotationMatrix().col(2), &px));
        truth.push_back(px);
        reach_min = reach_min.cwiseMin(px);
        reach_max = reach_max.cwiseMax(px);
      }
      ++total;
      std::vector<cv::Point2f> detected;
      const cv::Size pattern(options.board.cols, options.board.rows);
      if (!cv::findChessboardCorners(
              image, pattern, detected,
              cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
        continue;
      }
      cv::cornerSubPix(
          image, detected, cv::Size(5, 5), cv::Size(-1, -1),
          cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 50, 1e-3));
      ++found;
      sum_sq += BestSumSquared(detected, truth);
      corners += static_cast<int>(truth.size());
    }
  }
  const double rms = std::sqrt(sum_sq / std::max(1, corners));
  std::printf(
      "chessboard: %d/%d views found, corner RMS %.3f px, reach x %.0f..%.0f "
      "y %.0f..%.0f\n",
      found, total, rms, reach_min.x(), reach_max.x(), reach_min.y(), reach_max.y());
  EXPECT_GE(found, 0.9 * total);
  EXPECT_LE(rms, 0.3);
  // Inner corners come within 10 % of the image size of every edge (the outer squares
  // themselves reach the border).
  EXPECT_LT(reach_min.x(), 0.1 * 960);
  EXPECT_GT(reach_max.x(), 0.9 * 960);
  EXPECT_LT(reach_min.y(), 0.1 * 540);
  EXPECT_GT(reach_max.y(), 0.9 * 540);
}

}  // namespace
}  // namespace hoikit
