#include "hoikit/pipeline/image_pairing.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

TEST(MatchMoments, SharedFileNamesWin) {
  const MomentNames m = MatchMoments({{"001.png", "002.png"}, {"002.png", "left3.png"}});
  EXPECT_EQ(m.match, MomentMatch::kFileName);
  EXPECT_EQ(m.keys[1][0], "002.png");
}

TEST(MatchMoments, OtherwiseTheLastNumberInTheName) {
  // OpenCV's stereo sample; and differently padded frame numbers.
  const MomentNames m =
      MatchMoments({{"left01.jpg", "left14.jpg"}, {"right14.jpg", "right01.jpg"}});
  EXPECT_EQ(m.match, MomentMatch::kNumberInName);
  EXPECT_EQ(m.keys[0], (std::vector<std::string>{"1", "14"}));
  EXPECT_EQ(m.keys[1], (std::vector<std::string>{"14", "1"}));
  const MomentNames padded =
      MatchMoments({{"cam_a_frame_7.png"}, {"cam_b_frame_007.png"}, {"x_0.png"}});
  EXPECT_EQ(padded.match, MomentMatch::kNumberInName);
  EXPECT_EQ(padded.keys[1][0], "7");
  EXPECT_EQ(padded.keys[2][0], "0");
}

TEST(MatchMoments, AmbiguousNumbersMatchNothing) {
  // Two images of one camera end in the same number: the numbers are not moments.
  const MomentNames m = MatchMoments({{"a1_1.png", "b2_1.png"}, {"c1.png"}});
  EXPECT_EQ(m.match, MomentMatch::kNone);
  EXPECT_EQ(m.keys[0][0], "a1_1.png");
  EXPECT_EQ(MatchMoments({{"left.png"}, {"right.png"}}).match, MomentMatch::kNone);
}

}  // namespace
}  // namespace hoikit
