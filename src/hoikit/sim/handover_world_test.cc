#include "hoikit/sim/handover_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hoikit {
namespace {

struct Sequence {
  HandoverSequenceInfo info;
  std::vector<HandoverSimFrame> frames;
};

Sequence Simulate(const HandoverWorldOptions& options, int index) {
  Sequence s;
  s.info = SimulateHandoverSequence(options, index, [&](HandoverSimFrame&& f) {
    s.frames.push_back(std::move(f));
  });
  return s;
}

std::vector<HandoverState> StateRuns(const Sequence& s) {
  std::vector<HandoverState> runs;
  for (const HandoverSimFrame& f : s.frames) {
    if (runs.empty() || runs.back() != f.state) runs.push_back(f.state);
  }
  return runs;
}

TEST(HandoverWorld, EverySequenceGoesThroughTheHandoverInOrder) {
  HandoverWorldOptions options;
  for (int i = 0; i < 3; ++i) {
    const Sequence s = Simulate(options, i);
    using S = HandoverState;
    EXPECT_EQ(StateRuns(s), (std::vector<S>{S::kIdle, S::kApproach, S::kGrasp, S::kOffer,
                                            S::kTransfer, S::kReleased, S::kIdle}))
        << s.info.name;
    // The gate's truth is on for one stretch, on the target.
    int switches = 0;
    for (std::size_t f = 1; f < s.frames.size(); ++f) {
      switches += (s.frames[f].gate == GateDecision::kHandObject) !=
                  (s.frames[f - 1].gate == GateDecision::kHandObject);
      if (s.frames[f].gate == GateDecision::kHandObject) {
        EXPECT_EQ(s.frames[f].target, 0);
      }
    }
    EXPECT_EQ(switches, 2) << s.info.name;
  }
}

TEST(HandoverWorld, DistractorsOverlapTheHandInTheImageButNotInDepth) {
  HandoverWorldOptions options;
  const Sequence s = Simulate(options, 0);
  int overlapping = 0;
  for (const HandoverSimFrame& f : s.frames) {
    for (std::size_t o = 1; o < f.objects.size(); ++o) {
      const Eigen::Vector3d& centre = f.objects[o].cam_from_object.translation;
      EXPECT_GT((centre - f.palm_in_cam).norm(), options.states.leave_distance_m);
      EXPECT_GT(centre.z() - f.palm_in_cam.z(), 0.35);
      if (f.detections.hands.empty()) continue;
      if (IntersectionArea(f.detections.hands[0].box, f.objects[o].box) > 0.0) {
        ++overlapping;
        break;
      }
    }
  }
  EXPECT_GE(overlapping, 30);
}

TEST(HandoverWorld, SameSeedSameFramesAndDroppedDepthFrames) {
  HandoverWorldOptions options;
  options.depth_drop_probability = 0.2;
  const Sequence a = Simulate(options, 1), b = Simulate(options, 1);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  int dropped = 0;
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    ASSERT_EQ(a.frames[f].depth.has_value(), b.frames[f].depth.has_value());
    if (a.frames[f].depth) {
      EXPECT_EQ(a.frames[f].depth->millimetres, b.frames[f].depth->millimetres);
    } else {
      ++dropped;
    }
    ASSERT_EQ(a.frames[f].detections.objects.size(), b.frames[f].detections.objects.size());
    for (std::size_t o = 0; o < a.frames[f].detections.objects.size(); ++o) {
      EXPECT_EQ(a.frames[f].detections.objects[o].box.x0, b.frames[f].detections.objects[o].box.x0);
    }
  }
  EXPECT_GT(dropped, a.frames.size() / 10);
  EXPECT_LT(dropped, a.frames.size() / 3);
}

TEST(HandoverWorld, DepthNoiseGrowsWithTheSquareOfTheDistance) {
  HandoverWorldOptions options;
  const Sequence s = Simulate(options, 0);
  // The wall at 1.6 m in the top-left corner (no object, no hand there).
  const DepthImage& d = *s.frames[0].depth;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = 2; y < 30; ++y) {
    for (int x = 150; x < 250; ++x) {
      if (d.at(x, y) == 0) continue;
      const double z = 1e-3 * d.at(x, y);
      sum += z;
      sum2 += z * z;
      ++n;
    }
  }
  ASSERT_GT(n, 2000);
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.6, 0.001);
  const double expected = 0.08 * 1.6 * 1.6 / (940.0 * 0.055);  // 3.96 mm
  EXPECT_NEAR(sigma, expected, 0.15 * expected);
}

}  // namespace
}  // namespace hoikit
