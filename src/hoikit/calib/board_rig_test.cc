#include "hoikit/calib/board_rig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "hoikit/calib/camera_error.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

Camera Wide(double fx, double cx) {
  Camera c = Camera::Pinhole(CameraModel::kOpenCV, 1280, 720, fx, fx * 1.001, cx, 361.0);
  c.SetDistortion({-0.22, 0.05, 2e-4, -1e-4, -0.004});
  return c;
}

struct RigScene {
  Chessboard board{9, 6, 0.035};
  std::vector<Camera> cameras = {Wide(640, 641), Wide(655, 635), Wide(630, 645)};
  std::vector<Rigid3d> cam_from_ref;
  std::vector<BoardRigCamera> input;
};

// Three cameras side by side, converging on the working volume; a board waved in
// front. Every fourth moment camera 2 reports the corners in 180-degree-rotated order.
RigScene MakeRigScene(int moments) {
  RigScene scene;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Matrix3d r(Eigen::AngleAxisd(-0.25 * c, Eigen::Vector3d::UnitY()));
    scene.cam_from_ref.emplace_back(r, Eigen::Vector3d(-0.2 * c, 0.01 * c, 0.03 * c));
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  const int n = scene.board.NumCorners();
  const Eigen::Vector3d centre(4 * 0.035, 2.5 * 0.035, 0);
  scene.input.resize(3);
  for (int c = 0; c < 3; ++c) scene.input[c].name = "cam" + std::to_string(c);
  for (int m = 0, made = 0; made < moments && m < 100000; ++m) {
    const Eigen::Matrix3d r =
        (Eigen::AngleAxisd(0.6 * u(rng), Eigen::Vector3d(u(rng), u(rng), 0).normalized()) *
         Eigen::AngleAxisd(0.4 * u(rng), Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const Eigen::Vector3d at(0.2 + 0.35 * u(rng), 0.2 * u(rng), 0.7 + 0.25 * u(rng));
    const Rigid3d ref_from_board(r, at - r * centre);
    int seen = 0;
    char name[16];
    std::snprintf(name, sizeof(name), "%03d.png", made);
    std::vector<BoardView> views(3);
    for (int c = 0; c < 3; ++c) {
      const Rigid3d cam_from_board = scene.cam_from_ref[c] * ref_from_board;
      views[c].name = name;
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d x = cam_from_board * scene.board.CornerInBoard(i);
        const Eigen::Vector2d px = scene.cameras[c].ImgFromCam(x);
        if (x.z() <= 0.1 || !scene.cameras[c].IsInside(px, 5.0)) {
          views[c].pixels.clear();
          break;
        }
        views[c].pixels.push_back(px + Eigen::Vector2d(noise(rng), noise(rng)));
        views[c].points_in_board.push_back(scene.board.CornerInBoard(i));
      }
      seen += !views[c].pixels.empty();
    }
    if (seen < 2) continue;
    ++made;
    for (int c = 0; c < 3; ++c) {
      if (views[c].pixels.empty()) continue;
      if (c == 2 && made % 4 == 0) std::reverse(views[c].pixels.begin(), views[c].pixels.end());
      scene.input[c].views.push_back(views[c]);
    }
  }
  for (BoardRigCamera& camera : scene.input) {
    camera.intrinsics = CalibrateIntrinsics(camera.views, 1280, 720, {});
  }
  return scene;
}

TEST(CalibrateBoardRig, RecoversRelativePoses) {
  const RigScene scene = MakeRigScene(40);
  const BoardRigSummary summary = CalibrateBoardRig(scene.input, scene.board, {});
  ASSERT_EQ(summary.cameras.size(), 3u);
  EXPECT_TRUE(summary.unconnected.empty());
  for (int c = 1; c < 3; ++c) {
    const BoardRigCameraResult& result = summary.cameras[c];
    ASSERT_TRUE(result.connected);
    const PoseError error = ComparePoses(scene.cam_from_ref[c], result.cam_from_ref);
    EXPECT_LE(error.rot_err_deg, 0.05) << result.name;
    EXPECT_LE(error.trans_err_mm, 0.5) << result.name;
    EXPECT_NEAR(result.baseline_m, scene.cam_from_ref[c].Inverse().translation.norm(), 5e-4);
    EXPECT_LT(result.stats.rms_px, 0.1) << result.name;  // flipped views were matched
  }
  EXPECT_TRUE(summary.Accepted()) << summary.rejection;
  EXPECT_EQ(summary.NumMomentsLeftOut(), 0);
  ASSERT_FALSE(summary.moments.empty());
  EXPECT_LT(summary.moments.front().disagreement, 1.0);  // the worst moment agrees
}

// Camera 1's views named one moment off (its view of moment k called k+1): no board
// pose per moment fits both cameras, whatever the rig.
TEST(CalibrateBoardRig, RejectsViewsPairedOneMomentOff) {
  RigScene scene = MakeRigScene(16);
  scene.input.resize(2);
  std::vector<BoardView>& views = scene.input[1].views;
  const std::string first = views.front().name;
  for (std::size_t v = 0; v + 1 < views.size(); ++v) views[v].name = views[v + 1].name;
  views.back().name = first;
  const BoardRigSummary summary = CalibrateBoardRig(scene.input, scene.board, {});
  ASSERT_FALSE(summary.Accepted());
  EXPECT_NE(summary.rejection.find("views of cam0 and cam1 do not show the same board "
                                   "pose: are they paired?"),
            std::string::npos)
      << summary.rejection;
  // The worst moment is named, with its figures.
  ASSERT_FALSE(summary.moments.empty());
  EXPECT_NE(summary.rejection.find(summary.moments.front().name), std::string::npos);
  EXPECT_GT(summary.moments.front().disagreement, 1.0);
  EXPECT_GT(summary.NumMomentsLeftOut() * 2, static_cast<int>(summary.moments.size()));
}

// Two of camera 1's views swapped: those two moments disagree and are left out; the
// rest give the true rig.
TEST(CalibrateBoardRig, LeavesOutAFewDisagreeingMoments) {
  RigScene scene = MakeRigScene(16);
  scene.input.resize(2);
  std::vector<BoardView>& views = scene.input[1].views;
  ASSERT_GE(views.size(), 8u);
  const std::string a = views[3].name, b = views[7].name;
  std::swap(views[3].name, views[7].name);
  const BoardRigSummary summary = CalibrateBoardRig(scene.input, scene.board, {});
  ASSERT_TRUE(summary.Accepted()) << summary.rejection;
  ASSERT_EQ(summary.NumMomentsLeftOut(), 2);
  std::vector<std::string> left_out;
  for (const BoardRigMoment& m : summary.moments) {
    if (!m.used) left_out.push_back(m.name);
  }
  std::sort(left_out.begin(), left_out.end());
  EXPECT_EQ(left_out, (std::vector<std::string>{std::min(a, b), std::max(a, b)}));
  const PoseError error = ComparePoses(scene.cam_from_ref[1], summary.cameras[1].cam_from_ref);
  EXPECT_LE(error.rot_err_deg, 0.05);
  EXPECT_LE(error.trans_err_mm, 0.5);
  EXPECT_EQ(summary.cameras[1].views.count(a), 0u);
}

TEST(CalibrateBoardRig, ReportsCamerasThatNeverShareAView) {
  RigScene scene = MakeRigScene(30);
  for (BoardView& view : scene.input[2].views) view.name = "alone_" + view.name;
  for (std::size_t v = 0; v < scene.input[2].views.size(); ++v) {
    scene.input[2].intrinsics.views[v].name = scene.input[2].views[v].name;
  }
  const BoardRigSummary summary = CalibrateBoardRig(scene.input, scene.board, {});
  ASSERT_EQ(summary.unconnected, std::vector<std::string>{"cam2"});
  EXPECT_TRUE(summary.cameras[1].connected);
}

}  // namespace
}  // namespace hoikit
