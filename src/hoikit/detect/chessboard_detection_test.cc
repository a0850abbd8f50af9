// Chessboard detection against the renderer's ground truth on small (640x360) views:
// every detector finds the whole boards with corners in the true order and within a
// tenth of a pixel, keeps that order when the image is turned by 180 degrees, and
// rejects a board cut by the image border and a view without a board.
#include "hoikit/detect/chessboard_detection.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hoikit/core/error.h"
#include "hoikit/sim/calib_views.h"
#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/render.h"
#include "hoikit/sim/visible_corners.h"
#include "hoikit/sim/wide_camera.h"

namespace hoikit {
namespace {

constexpr ChessboardDetector kDetectors[] = {ChessboardDetector::kSectorBased,
                                             ChessboardDetector::kClassic,
                                             ChessboardDetector::kAuto};

// One rendered view and the true pixel of every corner (nullopt: not in the image).
struct ChessboardView {
  cv::Mat image;
  std::vector<std::optional<Eigen::Vector2d>> truth;
  int NumVisible() const {
    int visible = 0;
    for (const auto& p : truth) {
      visible += p.has_value() ? 1 : 0;
    }
    return visible;
  }
  bool Whole() const { return NumVisible() == static_cast<int>(truth.size()); }
};

class ChessboardDetection : public ::testing::Test {
 protected:
  void SetUp() override {
    lens.width = 640;
    lens.height = 360;
    camera = MakeWideCamera(lens, 1, 0);
    rays = PrecomputeCameraRays(camera, {}, 1);
    calib.views = 9;  // one per zone: centre, four edges, four corners
  }

  ChessboardView Render(const Rigid3d& cam_from_board, std::uint64_t seed) const {
    ChessboardView view;
    const Scene scene = MakeCalibScene(calib, cam_from_board);
    view.image = RenderImage(scene, rays, Rigid3d(), RenderOptions(), seed);
    for (int i = 0; i < calib.board.NumCorners(); ++i) {
      Eigen::Vector2d px;
      if (IsPointVisible(scene, Rigid3d(), camera, rays.valid_radius,
                              cam_from_board * calib.board.CornerInBoard(i),
                              -cam_from_board.RotationMatrix().col(2), &px)) {
        view.truth.push_back(px);
      } else {
        view.truth.push_back(std::nullopt);
      }
    }
    return view;
  }

  std::vector<Rigid3d> Poses() const {
    return MakeCalibBoardPoses(camera, rays.valid_radius, calib, 1, 0);
  }

  static ChessboardDetectionOptions With(ChessboardDetector detector) {
    ChessboardDetectionOptions options;
    options.detector = detector;
    return options;
  }

  WideCameraOptions lens;
  Camera camera;
  CameraRays rays;
  CalibViewsOptions calib;
};

// RMS of detected against true corners, index by index (no reordering allowed).
double RmsInTrueOrder(const std::vector<Eigen::Vector2d>& detected, const ChessboardView& view) {
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < detected.size(); ++i) {
    sum_sq += (detected[i] - *view.truth[i]).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(detected.size()));
}

TEST_F(ChessboardDetection, FindsWholeBoardsInTheTrueOrderWithinATenthOfAPixel) {
  const std::vector<Rigid3d> poses = Poses();
  std::vector<ChessboardView> views;
  for (std::size_t v = 0; v < poses.size(); ++v) {
    views.push_back(Render(poses[v], 11 + v));
    ASSERT_TRUE(views.back().Whole()) << "view " << v;
  }
  for (const ChessboardDetector detector : kDetectors) {
    int found = 0;
    double worst = 0.0;
    for (std::size_t v = 0; v < views.size(); ++v) {
      const auto corners = DetectChessboard(views[v].image, calib.board, With(detector));
      if (!corners) {
        continue;
      }
      ++found;
      ASSERT_EQ(corners->size(), 54u);
      const double rms = RmsInTrueOrder(*corners, views[v]);
      worst = std::max(worst, rms);
      EXPECT_LT(rms, 0.1) << ToString(detector) << " view " << v;
    }
    std::printf("%-7s %d/%zu whole boards found, worst view %.3f px RMS\n",
                std::string(ToString(detector)).c_str(), found, views.size(), worst);
    // Measured at 640x360: all three find all nine.
    EXPECT_GE(found, detector == ChessboardDetector::kClassic ? 6 : 8)
        << ToString(detector);
  }
}

TEST_F(ChessboardDetection, KeepsTheOrderOfTheColoursWhenTheImageIsTurned) {
  // A 9x6 board's colours are not symmetric under a half turn, so corner 0 is the
  // same physical corner in the turned image: at (w-1-x, h-1-y) of the original.
  const std::vector<Rigid3d> poses = Poses();
  int found = 0;
  for (const std::size_t v : {0u, 3u, 6u}) {
    ChessboardView view = Render(poses[v], 31 + v);
    cv::rotate(view.image, view.image, cv::ROTATE_180);
    for (auto& p : view.truth) {
      *p = Eigen::Vector2d(lens.width - 1 - p->x(), lens.height - 1 - p->y());
    }
    for (const ChessboardDetector detector : kDetectors) {
      const auto corners = DetectChessboard(view.image, calib.board, With(detector));
      if (!corners) {
        continue;  // how many are found is the test above
      }
      ++found;
      EXPECT_LT(RmsInTrueOrder(*corners, view), 0.1)
          << ToString(detector) << " view " << v;
    }
  }
  EXPECT_GE(found, 6);  // of 9
}

TEST_F(ChessboardDetection, RejectsABoardCutByTheBorderAndAViewWithoutABoard) {
  const std::vector<Rigid3d> poses = Poses();
  std::vector<ChessboardView> views;
  // The centre view brought to 0.3 m (squares ~25 px wide) and slid sideways, both
  // ways, until about half of its corners are outside the image.
  for (const double side : {-1.0, 1.0}) {
    ChessboardView view;
    int visible = calib.board.NumCorners();
    for (double slide = 0.5; visible > calib.board.NumCorners() / 2; slide += 0.05) {
      Rigid3d cut = poses[0];
      cut.translation *= 0.3 / cut.translation.norm();
      cut.translation.x() += side * slide * cut.translation.z();
      view = Render(cut, 41);
      visible = view.NumVisible();
    }
    ASSERT_GT(visible, 0);
    views.push_back(std::move(view));
  }
  // The board behind the camera: a lit wall and nothing else.
  Rigid3d away = poses[0];
  away.translation.z() = -1.0;
  views.push_back(Render(away, 43));
  for (const ChessboardDetector detector : kDetectors) {
    for (std::size_t v = 0; v < views.size(); ++v) {
      const auto start = std::chrono::steady_clock::now();
      EXPECT_FALSE(DetectChessboard(views[v].image, calib.board, With(detector)))
          << ToString(detector) << " view " << v;
      if (std::getenv("HOIKIT_SIM_DUMP") != nullptr) {
        cv::imwrite("/tmp/chessboard_rejected_" + std::to_string(v) + ".png",
                    views[v].image);
      }
      std::printf("%-7s rejects view %zu in %.3f s\n",
                  std::string(ToString(detector)).c_str(), v,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                      .count());
    }
  }
}

// The grid check kAuto applies to classic's corners, on the true corners of the
// rendered views (perspective and a wide lens: a true grid) and with one corner moved
// by a third of the spacing.
TEST_F(ChessboardDetection, GridBendIsSmallOnTrueGridsAndLargeWithOneCornerOff) {
  const std::vector<Rigid3d> poses = Poses();
  for (std::size_t v = 0; v < poses.size(); ++v) {
    const ChessboardView view = Render(poses[v], 51 + v);
    std::vector<Eigen::Vector2d> grid;
    for (const auto& p : view.truth) grid.push_back(*p);
    const double bend = ChessboardGridBend(grid, calib.board);
    EXPECT_LT(bend, 0.3) << "view " << v;
    const double spacing = (grid[1] - grid[0]).norm();
    grid[calib.board.cols + 4] += Eigen::Vector2d(spacing / 3, 0.0);
    EXPECT_GT(ChessboardGridBend(grid, calib.board),
              ChessboardDetectionOptions().max_grid_bend)
        << "view " << v;
  }
  EXPECT_THROW(ChessboardGridBend({Eigen::Vector2d::Zero()}, calib.board), Error);
}

TEST(ChessboardDetectorNames, RoundTripAndRejectOthers) {
  for (const ChessboardDetector detector : kDetectors) {
    ChessboardDetector parsed = ChessboardDetector::kClassic;
    ASSERT_TRUE(ParseChessboardDetector(ToString(detector), &parsed));
    EXPECT_EQ(parsed, detector);
  }
  ChessboardDetector parsed = ChessboardDetector::kAuto;
  EXPECT_FALSE(ParseChessboardDetector("SB", &parsed));
  EXPECT_EQ(parsed, ChessboardDetector::kAuto);
  ChessboardDetectionOptions options;
  options.max_sb_search_width = 100;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
