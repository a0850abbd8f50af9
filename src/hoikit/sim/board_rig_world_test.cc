// The shared-board rig world (no rendering): the layout the docs promise, and moments
// that both tie the cameras together and cover each camera's image.
#include "hoikit/sim/board_rig_world.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace hoikit {
namespace {

TEST(BoardRigWorld, RigLayoutAndLenses) {
  const BoardRigWorld world = MakeBoardRigWorld({});
  ASSERT_EQ(world.rig.cameras.size(), 4u);
  const Rigid3d& ref = world.rig.cameras[0].cam_from_rig;
  EXPECT_LT(RotationDistance(ref, Rigid3d()), 1e-12);
  EXPECT_LT(ref.translation.norm(), 1e-12);
  double min_baseline = 1e9, max_baseline = 0;
  for (std::size_t c = 1; c < 4; ++c) {
    const double b = world.rig.cameras[c].cam_from_rig.Inverse().translation.norm();
    min_baseline = std::min(min_baseline, b);
    max_baseline = std::max(max_baseline, b);
  }
  EXPECT_GE(min_baseline, 0.2);
  EXPECT_LE(max_baseline, 0.8);
  // Mixed lenses: the focal lengths differ by more than the per-camera variation.
  EXPECT_GT(world.rig.cameras[3].camera.fx() / world.rig.cameras[0].camera.fx(), 1.3);
  // The optical axes converge: each camera's axis passes within 5 cm of the volume
  // centre (stage origin).
  const Eigen::Vector3d centre_in_ref = world.ref_from_stage * Eigen::Vector3d::Zero();
  for (const RigCamera& cam : world.rig.cameras) {
    const Eigen::Vector3d x = cam.cam_from_rig * centre_in_ref;
    EXPECT_LT(std::hypot(x.x(), x.y()), 0.05) << cam.name;
    EXPECT_GT(x.z(), 0.6) << cam.name;
  }
}

TEST(BoardRigWorld, MomentsTieTheCamerasAndCoverTheImages) {
  BoardRigWorldOptions options;
  options.lens.width = 960;
  options.lens.height = 540;
  const BoardRigWorld world = MakeBoardRigWorld(options);
  ASSERT_EQ(world.moments.size(), 48u);
  const int n = 4;
  int all = 0, subset = 0;
  std::vector<int> full(n, 0);
  std::vector<Eigen::Vector2d> reach_min(n, Eigen::Vector2d(1e9, 1e9));
  std::vector<Eigen::Vector2d> reach_max(n, Eigen::Vector2d(-1e9, -1e9));
  const Chessboard& board = options.board.board;
  for (const BoardMoment& m : world.moments) {
    const int seen =
        static_cast<int>(std::count(m.full_view.begin(), m.full_view.end(), true));
    all += seen == n;
    subset += seen >= 1 && seen < n;
    if (m.target_camera >= 0) {
      EXPECT_TRUE(m.full_view[m.target_camera]);
    }
    for (int c = 0; c < n; ++c) {
      if (!m.full_view[c]) continue;
      ++full[c];
      const RigCamera& cam = world.rig.cameras[c];
      for (int i = 0; i < board.NumCorners(); ++i) {
        const Eigen::Vector2d px = cam.camera.ImgFromCam(
            cam.cam_from_rig * (m.ref_from_board * board.CornerInBoard(i)));
        reach_min[c] = reach_min[c].cwiseMin(px);
        reach_max[c] = reach_max[c].cwiseMax(px);
      }
    }
  }
  EXPECT_GE(all, 10);     // most shared moments reach every camera
  EXPECT_GE(subset, 10);  // coverage moments are seen by a subset
  for (int c = 0; c < n; ++c) {
    EXPECT_GE(full[c], 20) << c;
    // Corners come within 15 % of the image size of every edge.
    EXPECT_LT(reach_min[c].x(), 0.15 * 960) << c;
    EXPECT_GT(reach_max[c].x(), 0.85 * 960) << c;
    EXPECT_LT(reach_min[c].y(), 0.15 * 540) << c;
    EXPECT_GT(reach_max[c].y(), 0.85 * 540) << c;
  }
}

TEST(BoardRigWorld, SameSeedSameWorldOtherSeedOther) {
  const BoardRigWorld a = MakeBoardRigWorld({});
  const BoardRigWorld b = MakeBoardRigWorld({});
  BoardRigWorldOptions other;
  other.seed = 2;
  const BoardRigWorld c = MakeBoardRigWorld(other);
  for (std::size_t k = 0; k < a.moments.size(); ++k) {
    EXPECT_EQ(a.moments[k].ref_from_board.translation,
              b.moments[k].ref_from_board.translation);
  }
  EXPECT_EQ(a.rig.cameras[1].camera.params, b.rig.cameras[1].camera.params);
  EXPECT_NE(a.rig.cameras[1].camera.params, c.rig.cameras[1].camera.params);
}

}  // namespace
}  // namespace hoikit
