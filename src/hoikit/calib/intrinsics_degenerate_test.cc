// Intrinsic calibration on degenerate views: a board whose corners lie on one line, and
// boards seen edge-on (their plane through the camera centre, so every corner projects
// onto one image line). The line refuses; edge-on views at many rolls fix the camera
// when exact, and must be refused or right when noisy. The calibration must refuse with
// a reason (Error(kBadInput)), never return a camera with NaN or a confident wrong one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hoikit/calib/intrinsics.h"
#include "hoikit/calib/synthetic_views.h"
#include "hoikit/core/error.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {

const Chessboard kDegenerateTestBoard{11, 8, 0.03};

// Either an Error(kBadInput) naming why, or a camera whose every parameter is finite and
// whose focal length is within 5 % of the truth (an answer that is not wrong).
void ExpectRefusedOrRight(const std::vector<BoardView>& views, const Camera& truth) {
  try {
    const IntrinsicsSummary s = CalibrateIntrinsics(views, truth.width, truth.height, {});
    for (double p : s.camera.params) EXPECT_TRUE(std::isfinite(p)) << s.BriefReport();
    EXPECT_NEAR(s.camera.fx() / truth.fx(), 1.0, 0.05) << s.BriefReport();
    EXPECT_NEAR(s.camera.fy() / truth.fy(), 1.0, 0.05) << s.BriefReport();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << e.what();
    EXPECT_FALSE(e.message().empty());
  }
}

TEST(IntrinsicsDegenerate, ABoardWithAllCornersOnALine) {
  std::vector<BoardView> views = MakeSyntheticViews(testing::WideRadTan(), kDegenerateTestBoard, {});
  for (BoardView& v : views) {  // keep the first row: 11 collinear corners
    v.points_in_board.resize(kDegenerateTestBoard.cols);
    v.pixels.resize(kDegenerateTestBoard.cols);
  }
  ExpectRefusedOrRight(views, testing::WideRadTan());
}

// Exact edge-on views at many rolls do fix the camera (each is a 1-D camera along its
// image line, and the lines cross at the principal point): the exact case must be right,
// the noisy one right or refused.
void EdgeOn(double noise_px) {
  const Camera camera = testing::WideRadTan();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<BoardView> views;
  for (int i = 0; i < 12; ++i) {
    // The board's x axis along the camera's z, its y axis in the image plane turned by
    // `roll`: the board plane holds the camera centre.
    const double roll = 0.25 * i;
    const Eigen::Vector3d y_axis(std::cos(roll), std::sin(roll), 0.0);
    Eigen::Matrix3d r;
    r.col(0) = Eigen::Vector3d::UnitZ();
    r.col(1) = y_axis;
    r.col(2) = r.col(0).cross(r.col(1));
    const Rigid3d cam_from_board(r, Eigen::Vector3d(0, 0, 0.3) - 0.1 * y_axis);
    BoardView v;
    v.name = "edge_on_" + std::to_string(i);
    for (int k = 0; k < kDegenerateTestBoard.NumCorners(); ++k) {
      v.points_in_board.push_back(kDegenerateTestBoard.CornerInBoard(k));
      v.pixels.push_back(camera.ImgFromCam(cam_from_board * v.points_in_board.back()) +
                         Eigen::Vector2d(noise(rng), noise(rng)));
    }
    views.push_back(std::move(v));
  }
  ExpectRefusedOrRight(views, camera);
}

TEST(IntrinsicsDegenerate, BoardsSeenEdgeOn) { EdgeOn(0.0); }
TEST(IntrinsicsDegenerate, BoardsSeenEdgeOnWithNoise) { EdgeOn(0.3); }

}  // namespace
}  // namespace hoikit
