#include "hoikit/pipeline/hand_model_stage.h"

#include <gtest/gtest.h>

#include "hoikit/core/error.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

TEST(HandModelStage, TellsTheHandFromMANOsFileNames) {
  EXPECT_EQ(HandSideFromFileName("models/MANO_RIGHT.pkl"), HandSide::kRight);
  EXPECT_EQ(HandSideFromFileName("mano_left.pkl"), HandSide::kLeft);
  EXPECT_EQ(HandSideFromFileName("right/model.pkl"), std::nullopt);  // the name only
  EXPECT_EQ(HandSideFromFileName("LEFT_to_RIGHT.pkl"), std::nullopt);
}

TEST(HandModelStage, ChecksTheTipsOption) {
  HandModelImportOptions options;
  for (const char* good : {"smplx", "manotorch", "744,320,443,554,671"}) {
    options.tips = good;
    EXPECT_NO_THROW(options.Check()) << good;
  }
  for (const char* bad : {"hamer", "1,2,3,4", "1,2,3,4,x", "1,2,3,4,-5", "1,2,3,4,5,6"}) {
    options.tips = bad;
    EXPECT_NE(
        testing::ErrorMessage([&] { options.Check(); }, ErrorKind::kUsage).find("--tips"),
        std::string::npos)
        << bad;
  }
}

TEST(HandModelStage, WritesAndDescribesTheStandIn) {
  const testing::TempDir dir;
  const HandModelInfo written = MakeStandInModel(HandSide::kLeft, dir / "left.hkm");
  const HandModelInfo read = HandModelInfoOfFile(dir / "left.hkm");
  EXPECT_EQ(read.side, HandSide::kLeft);
  EXPECT_EQ(read.origin, HandMeshOrigin::kStandIn);
  EXPECT_TRUE(read.closed);
  EXPECT_EQ(read.vertices, 413);
  EXPECT_EQ(read.file_bytes, written.file_bytes);
  EXPECT_GT(read.file_bytes, 413 * 3 * 135 * 4);  // posedirs alone (float32)
  EXPECT_NEAR(read.wrist_to_middle_tip, 0.183, 0.001);
  EXPECT_LT(read.weights_sum_error, 1e-12);
}

TEST(HandModelStage, AMissingPickleIsBadInputNamingIt) {
  const std::string message = testing::ErrorMessage(
      [] { ImportManoModel("/nonexistent/MANO_RIGHT.pkl", "/tmp/x.hkm", {}); },
      ErrorKind::kBadInput);
  EXPECT_NE(message.find("/nonexistent/MANO_RIGHT.pkl"), std::string::npos);
}

}  // namespace
}  // namespace hoikit
