// hands fit on small synthetic sessions whose hands are the stand-in mesh model:
// measured against the true meshes of ground_truth/hand_meshes.jsonl.
#include "hoikit/pipeline/hands_fit_stage.h"

#include <gtest/gtest.h>

#include "hoikit/io/hands/hand_fit_jsonl.h"
#include "hoikit/io/hands/mesh_truth_jsonl.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

void Simulate(const std::filesystem::path& dir, RigKind rig, int cameras, int frames) {
  HandsMultiviewSessionOptions options;
  options.world.rig = rig;
  options.world.num_cameras = cameras;
  options.world.num_frames = frames;
  WriteHandsMultiviewSession(dir, options);
}

// 2 px noise and 20 % gross errors on a 6-camera ring: the fitted keypoints are closer
// to the truth than the triangulated ones they were fitted to, the mesh within 2 mm.
TEST(HandsFitStage, BeatsTriangulationOnARing) {
  testing::TempDir dir;
  Simulate(dir.path(), RigKind::kRing, 6, 16);
  ASSERT_TRUE(HasMeshTruth(dir.path()));
  const HandsFitSummary s = FitHandSession(dir.path(), HandsFitOptions{});
  ASSERT_TRUE(s.evaluation);
  const HandFitEvaluation& e = *s.evaluation;
  std::printf(
      "ring: MPJPE %.3f mm, triangulated %.3f mm, oracle %.3f mm, MPVPE %.3f mm, "
      "PA-MPVPE %.3f mm, %d hand-frames, %.1f frames/s\n",
      e.mpjpe_mm, e.triangulated_mpjpe_mm, e.oracle_mpjpe_mm, e.mpvpe_mm, e.pa_mpvpe_mm,
      s.hand_frames, s.FramesPerSecond());
  EXPECT_GE(s.hand_frames, 20);  // 2 hands x the rows every camera started (late starts)
  EXPECT_LT(e.mpjpe_mm, 0.9 * e.triangulated_mpjpe_mm);
  EXPECT_LT(e.mpjpe_mm, e.oracle_mpjpe_mm);
  ASSERT_TRUE(e.has_mesh);
  EXPECT_LT(e.mpvpe_mm, 2.0);
  EXPECT_LE(e.pa_mpvpe_mm, e.mpvpe_mm);
  // The file: every fitted hand-frame, read back, finite.
  const std::vector<FittedRow> rows = ReadHandFitJsonl(s.out);
  int hands = 0;
  for (const FittedRow& row : rows) {
    for (const FittedHandRecord& h : row.hands) {
      ++hands;
      EXPECT_EQ(h.shape.size(), 10);
      EXPECT_EQ(h.fit.hand_pose.size(), 45);
      for (const Eigen::Vector3d& p : h.fit.keypoints) EXPECT_TRUE(p.allFinite());
    }
  }
  EXPECT_EQ(hands, s.hand_frames);
}

// The 4-camera box: fewer views, the fit still beats the triangulation it starts from
// and the per-frame oracle, the mesh within 2 mm.
TEST(HandsFitStage, BeatsTriangulationInTheBox) {
  testing::TempDir dir;
  Simulate(dir.path(), RigKind::kBox, 4, 16);
  HandsFitOptions options;
  options.meshes = true;
  const HandsFitSummary s = FitHandSession(dir.path(), options);
  ASSERT_TRUE(s.evaluation);
  const HandFitEvaluation& e = *s.evaluation;
  std::printf("box: MPJPE %.3f mm, triangulated %.3f mm, oracle %.3f mm, MPVPE %.3f mm\n",
              e.mpjpe_mm, e.triangulated_mpjpe_mm, e.oracle_mpjpe_mm, e.mpvpe_mm);
  EXPECT_LT(e.mpjpe_mm, 0.9 * e.triangulated_mpjpe_mm);
  EXPECT_LT(e.mpjpe_mm, 0.9 * e.oracle_mpjpe_mm);
  EXPECT_LT(e.mpvpe_mm, 2.0);
  EXPECT_EQ(s.meshes_written, s.hand_frames);
}

TEST(HandsFitStage, AMissingOrWrongModelIsNamed) {
  testing::TempDir dir;
  Simulate(dir.path(), RigKind::kBox, 4, 4);
  HandsFitOptions options;
  options.models[1] = dir / "nope.hkm";
  const std::string missing =
      testing::ErrorMessage([&] { FitHandSession(dir.path(), options); });
  EXPECT_NE(missing.find("nope.hkm"), std::string::npos) << missing;
  options.models[1] = dir / "ground_truth" / "cameras.csv";  // not a model file
  const std::string wrong =
      testing::ErrorMessage([&] { FitHandSession(dir.path(), options); });
  EXPECT_NE(wrong.find("cameras.csv"), std::string::npos) << wrong;
}

}  // namespace
}  // namespace hoikit
