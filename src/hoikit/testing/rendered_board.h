// Chessboard images for the calibrate stage's tests: a pinhole view of a board
// rendered exactly through the plane's homography (OpenCV pixel centres), slightly
// blurred, and a set of such views from one or two cameras of a stereo rig, every
// corner inside 640x480 images. Header-only: the test that includes it links
// hoikit_markers and OpenCV's imgproc and imgcodecs (hoikit_pipeline does).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/markers/chessboard.h"

namespace hoikit::testing {

constexpr int kBoardPxPerSquare = 40;  // texture resolution of a square

// The 640x480 view of `board` at `cam_from_board` through the pinhole `k`.
inline cv::Mat RenderBoard(const Chessboard& board, const Eigen::Matrix3d& k,
                           const Rigid3d& cam_from_board) {
  const int s = kBoardPxPerSquare;
  const int squares_x = board.cols + 1, squares_y = board.rows + 1;
  cv::Mat texture((squares_y + 2) * s, (squares_x + 2) * s, CV_8U, cv::Scalar(230));
  for (int r = 0; r < squares_y; ++r) {
    for (int c = 0; c < squares_x; ++c) {
      if ((r + c) % 2 == 0) {
        cv::rectangle(texture, cv::Rect((c + 1) * s, (r + 1) * s, s, s), cv::Scalar(25),
                      cv::FILLED);
      }
    }
  }
  // Texture pixel (u, v) -> board point: the first inner corner lies between texture
  // pixels 2 s - 1 and 2 s, i.e. at u = 2 s - 0.5.
  const double p = board.square_m / s, o = 2 * s - 0.5;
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

// The reference camera of the stereo rig (f = 600 px, centred) and the second one
// (f = 620 px) with its pose cam1_from_cam0: 60 mm to the side, turned 4 degrees
// towards the board.
inline Eigen::Matrix3d StereoK(int camera) {
  const double f = camera == 0 ? 600.0 : 620.0;
  Eigen::Matrix3d k;
  k << f, 0, 319.5, 0, f, 239.5, 0, 0, 1;
  return k;
}
inline Rigid3d StereoCam1FromCam0() {
  return Rigid3d(
      Eigen::Matrix3d(Eigen::AngleAxisd(-4.0 * M_PI / 180.0, Eigen::Vector3d::UnitY())),
      Eigen::Vector3d(-0.06, 0.0, 0.0));
}

// cam0_from_board of view i of n: varied tilts and positions 0.45-0.6 m away.
inline Rigid3d BoardPose(const Chessboard& board, int i, int n) {
  const Eigen::Vector3d centre((board.cols - 1) * board.square_m / 2,
                               (board.rows - 1) * board.square_m / 2, 0);
  const double a = 2 * M_PI * i / n;
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(0.45 * std::cos(a), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.45 * std::sin(a), Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  const Eigen::Vector3d at(0.08 * std::cos(a), 0.05 * std::sin(a), 0.45 + 0.02 * i);
  return Rigid3d(r, at - r * centre);
}

// Writes `n` views "000.png", ... of `board` as camera `camera` (0 or 1) of the
// stereo rig sees them into `folder` (created), and returns their paths.
inline std::vector<std::filesystem::path> WriteBoardViews(
    const std::filesystem::path& folder, const Chessboard& board, int n, int camera = 0) {
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> paths;
  for (int i = 0; i < n; ++i) {
    char file[16];
    std::snprintf(file, sizeof(file), "%03d.png", i);
    paths.push_back(folder / file);
    const Rigid3d cam0_from_board = BoardPose(board, i, n);
    const Rigid3d cam_from_board =
        camera == 0 ? cam0_from_board : StereoCam1FromCam0() * cam0_from_board;
    cv::imwrite(paths.back().string(),
                RenderBoard(board, StereoK(camera), cam_from_board));
  }
  return paths;
}

}  // namespace hoikit::testing
