#include "hoikit/interaction/proximity_gate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hoikit/core/error.h"
#include "hoikit/interaction/hand_mask.h"

namespace hoikit {
namespace {

// A hand whose 21 keypoints fill its box on a 7 x 3 grid.
HandObservation Hand(const PixelBox& box) {
  HandObservation h;
  h.score = 0.95;
  h.box = box;
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    h.keypoints[k].pixel = {box.x0 + (k % 7 + 0.5) * box.Width() / 7,
                            box.y0 + (k / 7 + 0.5) * box.Height() / 3};
    h.keypoints[k].score = 0.9;
  }
  return h;
}

ObjectObservation Object(const PixelBox& box) {
  ObjectObservation o;
  o.class_name = "cup";
  o.score = 0.9;
  o.box = box;
  return o;
}

// Background at 2 m; the hand's pixels (its mask) at `hand_mm`, the object's box at
// `object_mm` (the hand drawn in front where they overlap).
DepthImage Depth(const PixelBox& hand, int hand_mm, const PixelBox& object, int object_mm) {
  const PixelMask mask = HandMaskOf(Hand(hand), 0.5);
  DepthImage d(320, 240);
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const Eigen::Vector2d p(x, y);
      d.at(x, y) = mask.Contains(x, y) ? hand_mm : (object.Contains(p) ? object_mm : 2000);
    }
  }
  return d;
}

struct GateRun {
  std::vector<GateResult> results;
};

// The hand slides right by 4 px per frame from x = 40 onto an object at x 120..160.
GateRun SlideOnto(int hand_mm, int object_mm, bool with_depth, int frames,
              const GateOptions& options = {}) {
  ProximityGate gate(options);
  GateRun run;
  const PixelBox object{120, 100, 160, 150};
  for (int f = 0; f < frames; ++f) {
    const double x = std::min(40.0 + 4.0 * f, 110.0);
    const PixelBox hand{x, 90, x + 50, 160};
    const DepthImage depth = Depth(hand, hand_mm, object, object_mm);
    InteractionFrame frame;
    frame.frame = f;
    frame.hands = {Hand(hand)};
    frame.objects = {Object(object)};
    frame.depth = with_depth ? &depth : nullptr;
    run.results.push_back(gate.Update(frame, {0}));
  }
  return run;
}

int FirstOn(const GateRun& run) {
  for (std::size_t f = 0; f < run.results.size(); ++f) {
    if (run.results[f].decision == GateDecision::kHandObject) return static_cast<int>(f);
  }
  return -1;
}

TEST(ProximityGate, OnAfterTheOverlapPersistsAndTheCuesHoldForOnFrames) {
  const GateRun run = SlideOnto(600, 600, true, 30);
  // The hand box x .. x + 50 with x = 40 + 4 f covers 5 % of the object's box
  // (min_overlap) from f = 8, when its rightmost keypoints (x + 46.4) are inside the
  // object's box grown by 15 % (x >= 114) too; the overlap has persisted 3 frames
  // (overlap_frames) at f = 10, by when every cue has been met for on_frames = 2
  // (the two are counted side by side).
  const int on = FirstOn(run);
  EXPECT_EQ(on, 10);
  for (int f = on; f < 30; ++f) {
    EXPECT_EQ(run.results[f].decision, GateDecision::kHandObject) << f;
  }
  EXPECT_EQ(run.results.back().track, 0);
  EXPECT_EQ(run.results.back().object, 0);
  EXPECT_THAT(run.results.back().reasons[0], ::testing::HasSubstr("hand-object"));
  EXPECT_EQ(run.results.front().decision, GateDecision::kHandOnly);
}

TEST(ProximityGate, ADistractorBehindTheHandNeverGates) {
  const GateRun run = SlideOnto(600, 850, true, 40);
  EXPECT_EQ(FirstOn(run), -1);
  const PairCues& cues = run.results.back().pairs[0];
  EXPECT_TRUE(cues.overlap_ok);
  EXPECT_TRUE(cues.geometry_ok);
  EXPECT_EQ(cues.depth, DepthCue::kFar);
  // The hand's interval [0.600, 0.600 + hand_thickness 0.020], the object's 0.850.
  EXPECT_NEAR(*cues.depth_gap_m, 0.23, 1e-9);
  EXPECT_THAT(run.results.back().reasons[0], ::testing::HasSubstr("depth gap 0.230 m >"));
}

TEST(ProximityGate, AFingerOnTheObjectIsInContactDespiteItsThickness) {
  // The hand's front 15 mm before the object's: a finger lying on it.
  EXPECT_GT(FirstOn(SlideOnto(600, 615, true, 40)), 0);
  GateOptions thin;
  thin.hand_thickness_m = 0.0;
  EXPECT_EQ(FirstOn(SlideOnto(600, 615, true, 40, thin)), -1);
}

TEST(ProximityGate, AFrameWithoutDepthKeepsThePairsLastDepthVerdict) {
  ProximityGate gate;
  const PixelBox object{120, 100, 160, 150}, hand{110, 90, 160, 160};
  const DepthImage depth = Depth(hand, 600, object, 850);
  InteractionFrame frame;
  frame.hands = {Hand(hand)};
  frame.objects = {Object(object)};
  frame.depth = &depth;
  // Seen 25 cm behind the hand, then frames without depth.
  for (int f = 0; f < 5; ++f) gate.Update(frame, {0});
  frame.depth = nullptr;
  for (int f = 0; f < 10; ++f) {
    const GateResult r = gate.Update(frame, {0});
    EXPECT_EQ(r.decision, GateDecision::kHandOnly);
    EXPECT_TRUE(r.pairs[0].depth_held);
    EXPECT_EQ(r.pairs[0].depth, DepthCue::kFar);
  }
}

TEST(ProximityGate, AnObjectSeenBetweenTheFingersIsNotTakenForTheHand) {
  // The hand's box covers the object's entirely; its mask does not cover it all, and
  // what the mask covers at the object's depth (25 cm behind) is the object.
  const GateRun run = SlideOnto(600, 850, true, 40);
  const PairCues& cues = run.results.back().pairs[0];
  EXPECT_DOUBLE_EQ(cues.overlap, 1.0);
  EXPECT_TRUE(cues.object_depth.ok);
  EXPECT_NEAR(cues.object_depth.median_m, 0.85, 1e-9);
}

TEST(ProximityGate, HysteresisAndMissedDetectionsKeepTheGateOn) {
  ProximityGate gate;
  const PixelBox object{120, 100, 160, 150}, hand{110, 90, 160, 160};
  const PixelBox away{10, 10, 40, 40};
  const DepthImage depth = Depth(hand, 600, object, 600);
  const auto step = [&](const PixelBox& hand_box, bool object_seen) {
    InteractionFrame frame;
    frame.hands = {Hand(hand_box)};
    if (object_seen) frame.objects = {Object(object)};
    frame.depth = &depth;
    return gate.Update(frame, object_seen ? std::vector<int>{0} : std::vector<int>{})
        .decision;
  };
  for (int f = 0; f < 6; ++f) step(hand, true);
  EXPECT_EQ(step(hand, true), GateDecision::kHandObject);
  // Two frames without the object: held.
  EXPECT_EQ(step(hand, false), GateDecision::kHandObject);
  EXPECT_EQ(step(hand, false), GateDecision::kHandObject);
  EXPECT_EQ(step(hand, true), GateDecision::kHandObject);
  // The hand leaves: off after off_frames = 3 frames.
  EXPECT_EQ(step(away, true), GateDecision::kHandObject);
  EXPECT_EQ(step(away, true), GateDecision::kHandObject);
  EXPECT_EQ(step(away, true), GateDecision::kHandOnly);
}

// A pair that is on, with the hand at `hand_mm` and the object at `object_mm` from
// frame 8 on (both at 600 mm before), and the hand's keypoints lost (scores below
// reach_keypoint_score) from then on when `keypoints_lost`: the decision of frames
// 8..13.
std::vector<GateDecision> AfterTheGrasp(int hand_mm, int object_mm, bool keypoints_lost) {
  ProximityGate gate;
  const PixelBox object{120, 100, 160, 150}, hand{110, 90, 160, 160};
  std::vector<GateDecision> decisions;
  for (int f = 0; f < 14; ++f) {
    const bool later = f >= 8;
    const DepthImage depth =
        later ? Depth(hand, hand_mm, object, object_mm) : Depth(hand, 600, object, 600);
    HandObservation h = Hand(hand);
    if (later && keypoints_lost) {
      for (Keypoint2D& k : h.keypoints) k.score = 0.05;
    }
    InteractionFrame frame;
    frame.hands = {h};
    frame.objects = {Object(object)};
    frame.depth = &depth;
    const GateDecision d = gate.Update(frame, {0}).decision;
    if (f == 7) {
      EXPECT_EQ(d, GateDecision::kHandObject);
    }
    if (later) decisions.push_back(d);
  }
  return decisions;
}

TEST(ProximityGate, OnceOnTheDepthCueHasHysteresis) {
  const std::vector<GateDecision> on(6, GateDecision::kHandObject);
  // The object's face 1 cm beyond the hand's back (600 + 20 mm thickness): a gap of
  // 10 mm > depth_proximity_m would not switch on, but keeps a grasp on
  // (depth_release_m = 20 mm) ...
  EXPECT_EQ(AfterTheGrasp(600, 630, false), on);
  // ... while 5 cm switches it off after off_frames = 3.
  const std::vector<GateDecision> off = AfterTheGrasp(600, 670, false);
  EXPECT_EQ(off[1], GateDecision::kHandObject);
  EXPECT_EQ(off[2], GateDecision::kHandOnly);
  GateOptions negative;
  negative.depth_release_m = -0.001;
  EXPECT_THROW(negative.Check(), Error);
}

TEST(ProximityGate, TheGeometricCueOnlySwitchesOn) {
  // No keypoint in reach any more while the boxes overlap and the depth says contact:
  // still holding.
  EXPECT_EQ(AfterTheGrasp(600, 600, true), std::vector<GateDecision>(6, GateDecision::kHandObject));
}

TEST(ProximityGate, NoHandIsNoHand) {
  ProximityGate gate;
  InteractionFrame frame;
  frame.objects = {Object({0, 0, 10, 10})};
  EXPECT_EQ(gate.Update(frame, {0}).decision, GateDecision::kNoHand);
}

TEST(GateOptions, CheckNamesTheField) {
  GateOptions options;
  options.on_frames = 0;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.depth.inner_fraction = 0.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
