#include "hoikit/interaction/handover_state.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

HandoverPredicates P(bool holding, bool near, bool away, bool offered = false,
                     bool engaged = false) {
  HandoverPredicates p;
  p.hand = !away || near || holding;
  p.holding = holding;
  p.near = near;
  p.away = away;
  p.offered = offered;
  p.engaged = engaged;
  return p;
}

TEST(HandoverState, TheHandoverInOrder) {
  using S = HandoverState;
  S s = S::kIdle;
  s = NextHandoverState(s, P(false, false, true));
  EXPECT_EQ(s, S::kIdle);
  s = NextHandoverState(s, P(false, true, false));
  EXPECT_EQ(s, S::kApproach);
  s = NextHandoverState(s, P(true, true, false));
  EXPECT_EQ(s, S::kGrasp);
  s = NextHandoverState(s, P(true, true, false, true));
  EXPECT_EQ(s, S::kOffer);
  s = NextHandoverState(s, P(true, true, false, true, true));
  EXPECT_EQ(s, S::kTransfer);
  s = NextHandoverState(s, P(true, true, false, false, true));  // offered no longer matters
  EXPECT_EQ(s, S::kTransfer);
  s = NextHandoverState(s, P(false, true, false));
  EXPECT_EQ(s, S::kReleased);
  s = NextHandoverState(s, P(false, false, false));  // between near and away
  EXPECT_EQ(s, S::kReleased);
  s = NextHandoverState(s, P(false, false, true));
  EXPECT_EQ(s, S::kIdle);
}

TEST(HandoverState, BackwardsAndShortcuts) {
  using S = HandoverState;
  EXPECT_EQ(NextHandoverState(S::kIdle, P(true, true, false)), S::kGrasp);
  EXPECT_EQ(NextHandoverState(S::kApproach, P(false, false, false)), S::kApproach);
  EXPECT_EQ(NextHandoverState(S::kApproach, P(false, false, true)), S::kIdle);
  EXPECT_EQ(NextHandoverState(S::kGrasp, P(false, true, false)), S::kApproach);
  EXPECT_EQ(NextHandoverState(S::kOffer, P(false, false, true)), S::kIdle);
  EXPECT_EQ(NextHandoverState(S::kOffer, P(true, true, false, false)), S::kGrasp);
  EXPECT_EQ(NextHandoverState(S::kGrasp, P(true, true, false, false, true)), S::kGrasp);
  EXPECT_EQ(NextHandoverState(S::kReleased, P(true, true, false)), S::kGrasp);
}

TEST(HandoverState, NamesRoundTrip) {
  for (int i = 0; i < kNumHandoverStates; ++i) {
    const auto s = static_cast<HandoverState>(i);
    HandoverState parsed;
    ASSERT_TRUE(ParseHandoverState(HandoverStateName(s), &parsed));
    EXPECT_EQ(parsed, s);
  }
  HandoverState parsed;
  EXPECT_FALSE(ParseHandoverState("holding", &parsed));
}

TEST(HandoverZone, MarginGrowsTheBox) {
  HandoverZone zone;
  zone.min_m = {-0.1, -0.1, 0.4};
  zone.max_m = {0.1, 0.1, 0.6};
  EXPECT_TRUE(zone.Contains({0.0, 0.0, 0.5}));
  EXPECT_FALSE(zone.Contains({0.11, 0.0, 0.5}));
  EXPECT_TRUE(zone.Contains({0.11, 0.0, 0.5}, 0.02));
}

}  // namespace
}  // namespace hoikit
