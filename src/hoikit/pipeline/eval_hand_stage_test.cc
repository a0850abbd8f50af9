// The eval hand stage from FreiHAND-layout files on disk (pred.json against
// training_xyz.json / training_verts.json, or against a pred.json-shaped truth): the
// figures against closed forms of a prediction that is the truth shifted by 10 mm.
#include "hoikit/pipeline/eval_hand_stage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

constexpr int kFrames = 4;
constexpr int kFailedFrame = 2;                // written as Python writes NaN
const Eigen::Vector3d kShift(0.01, 0.0, 0.0);  // metres

// Frame f's points as JSON, Python's shortest round-trip form, shifted by `shift`.
std::string Points(int f, int count, const Eigen::Vector3d& shift, bool nan) {
  std::string text = "[";
  char number[40];
  for (int i = 0; i < count; ++i) {
    text += i ? ", [" : "[";
    for (int c = 0; c < 3; ++c) {
      const double x =
          0.05 * std::sin(0.7 * i + 1.9 * c + f) + (c == 2 ? 0.6 : 0.0) + shift[c];
      std::snprintf(number, sizeof(number), "%.17g", x);
      text += (c ? ", " : "") + (nan ? std::string("NaN") : std::string(number));
    }
    text += "]";
  }
  return text + "]";
}

std::string FrameList(int count, const Eigen::Vector3d& shift, bool with_failure) {
  std::string text = "[";
  for (int f = 0; f < kFrames; ++f) {
    text += (f ? ", " : "") + Points(f, count, shift, with_failure && f == kFailedFrame);
  }
  return text + "]";
}

class EvalHandFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    testing::WriteText(pred_, "[" + FrameList(21, kShift, true) + ", " +
                                  FrameList(40, kShift, true) + "]");
    testing::WriteText(gt_xyz_, FrameList(21, zero, false));
    testing::WriteText(gt_verts_, FrameList(40, zero, false));
    testing::WriteText(gt_pred_shaped_, "[" + FrameList(21, zero, false) + ", " +
                                            FrameList(40, zero, false) + "]");
  }
  testing::TempDir dir_;
  const std::filesystem::path pred_ = dir_ / "pred.json";
  const std::filesystem::path gt_xyz_ = dir_ / "training_xyz.json";
  const std::filesystem::path gt_verts_ = dir_ / "training_verts.json";
  const std::filesystem::path gt_pred_shaped_ = dir_ / "gt.json";
};

TEST_F(EvalHandFiles, AShiftedPredictionHasItsShiftAsErrorAndNoneAfterAlignment) {
  const EvalHandSummary s = EvaluateHandFiles({pred_, {}, gt_xyz_, gt_verts_}, {});
  const HandEvalSummary& e = s.eval;
  EXPECT_EQ(e.num_frames, kFrames);
  EXPECT_EQ(e.num_evaluated, kFrames - 1);
  EXPECT_EQ(e.failed_frames, std::vector<int>{kFailedFrame});
  EXPECT_NEAR(e.keypoints.mean, 0.01, 1e-12);
  EXPECT_NEAR(e.keypoints_root_relative.mean, 0.0, 1e-12);
  EXPECT_NEAR(e.keypoints_pa.mean, 0.0, 1e-8);  // FreiHAND's alignment epsilon
  ASSERT_TRUE(e.vertices && e.vertices_pa);
  EXPECT_NEAR(e.vertices->mean, 0.01, 1e-12);
  EXPECT_NEAR(e.vertices_pa->mean, 0.0, 1e-8);
  // Every point is 10 mm off: PCK is 0 below 10 mm and 1 from it on (0..50 mm).
  EXPECT_NEAR(e.keypoints.auc, 1.0 - 0.01 / 0.05, 0.02);
  EXPECT_NEAR(e.keypoints_pa.auc, 1.0, 0.01);
}

TEST_F(EvalHandFiles, APredJsonShapedTruthGivesTheSameFiguresAsTheSplitLists) {
  const EvalHandSummary split = EvaluateHandFiles({pred_, {}, gt_xyz_, gt_verts_}, {});
  const EvalHandSummary whole = EvaluateHandFiles({pred_, gt_pred_shaped_, {}, {}}, {});
  EXPECT_EQ(split.BriefReport(), whole.BriefReport());
  EXPECT_EQ(split.eval.keypoints.mean, whole.eval.keypoints.mean);
  EXPECT_EQ(split.eval.vertices_pa->mean, whole.eval.vertices_pa->mean);
}

}  // namespace
}  // namespace hoikit
