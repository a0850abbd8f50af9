// The handover perception (handover_processor.h) on the simulated handover world
// (sim/handover_world.h), frame by frame in memory, scored against the world's ground
// truth with handover_evaluation.h: the states, their transitions, the gate against the
// distractors, the held object's pose from its 9 keypoints.
#include <gtest/gtest.h>

#include "hoikit/core/parallel.h"
#include "hoikit/pipeline/handover_evaluation.h"
#include "hoikit/pipeline/handover_processor.h"
#include "hoikit/pipeline/simulate_handover_stage.h"
#include "hoikit/sim/handover_scene.h"

namespace hoikit {
namespace {

// The keypoints the simulated detector gave for the current frame's objects.
class SimKeypoints : public ObjectKeypointSource {
 public:
  std::vector<std::vector<ObjectKeypoint>> keypoints;
  int calls = 0;
  std::optional<std::vector<ObjectKeypoint>> Keypoints(const HandoverInput&,
                                                       int object) override {
    ++calls;
    if (object < 0 || object >= static_cast<int>(keypoints.size())) return std::nullopt;
    return keypoints[object];
  }
};

struct SimRun {
  HandoverAccuracy accuracy;
  int frames = 0;
  int gated_frames = 0;
  int keypoint_calls = 0;  // the keypoint model's runs
};

SimRun RunOnTheWorld(const HandoverWorldOptions& world, HandoverProcessingOptions processing,
                     bool use_depth = true) {
  processing.states.zone = HandoverSceneZone();
  struct Sequence {
    std::vector<HandoverFrameResult> results;
    std::vector<HandoverTruth> truth;
    int gated_frames = 0, keypoint_calls = 0;
  };
  std::vector<Sequence> sequences(world.sequences);
  ParallelFor(0, sequences.size(), [&](std::size_t i) {
    Sequence& q = sequences[i];
    HandoverProcessor processor(HandoverCamera(), world.classes, processing);
    SimKeypoints keypoints;
    SimulateHandoverSequence(world, static_cast<int>(i), [&](HandoverSimFrame&& f) {
      HandoverInput input;
      input.frame = f.frame;
      input.t = f.t;
      input.hands = f.detections.hands;
      input.objects = f.detections.objects;
      if (use_depth && f.depth) {
        input.depth = std::move(f.depth);
        input.depth_status = "ok";
      }
      input.robot = RobotSample{f.frame, f.t, f.gripper_in_cam, f.contact};
      keypoints.keypoints = f.detections.object_keypoints;
      q.results.push_back(processor.Process(input, keypoints));
      q.gated_frames += q.results.back().gate.decision == GateDecision::kHandObject;
      q.truth.push_back(TruthOfSimFrame(f));
    });
    q.keypoint_calls = keypoints.calls;
  });
  HandoverEvaluation evaluation(world.classes);
  SimRun run;
  for (const Sequence& q : sequences) {
    run.frames += static_cast<int>(q.results.size());
    run.gated_frames += q.gated_frames;
    run.keypoint_calls += q.keypoint_calls;
    evaluation.AddSequence(q.results, q.truth);
  }
  run.accuracy = evaluation.Result();
  return run;
}

// The handover perception on the default world (3 sequences of ~9 s at 30 fps, 3
// distractors behind the hand's path, detector noise and misses, 1 % dropped depth
// frames). Measured (docs/handover.md "Measured"): state accuracy 98.4 %, transitions
// within 3 frames (mean 0.7), gate recall 99.1 %, precision 99.1 %. The world is
// seeded, so the figures are exact; the bars are the targets.
TEST(HandoverAccuracy, StatesGateAndPoseOnTheSimulatedHandover) {
  const SimRun run = RunOnTheWorld(HandoverWorldOptions(), HandoverProcessingOptions());
  const HandoverAccuracy& a = run.accuracy;
  ASSERT_GT(a.frames, 600);
  EXPECT_EQ(a.unmatched_frames, 0);
  EXPECT_GE(a.state_accuracy, 0.98);
  EXPECT_EQ(a.latency.missed, 0);
  EXPECT_LE(a.latency.max_frames, 3);
  EXPECT_LE(a.latency.mean_frames, 1.0);
  EXPECT_GE(a.gate_recall, 0.99);
  EXPECT_GE(a.gate_precision, 0.95);
  // The keypoint model ran only on gated frames, and the gate ruled out many.
  EXPECT_LE(run.keypoint_calls, run.gated_frames);
  EXPECT_LT(run.gated_frames, 0.7 * run.frames);
  // The held object's pose from its 9 noisy keypoints (5 % outliers).
  ASSERT_GT(a.pose.poses, 200);
  EXPECT_LT(a.pose.median_adds_fraction, 0.05);
  EXPECT_GE(a.pose.adds_below_10pct, 0.95);
  EXPECT_GE(a.pose.translation_covered, 0.5);
  EXPECT_GE(a.pose.rotation_covered, 0.5);
}

// Without the depth cue the distractors behind the hand, overlapping it in the image,
// get through: what the depth proximity is for.
TEST(HandoverAccuracy, WithoutDepthTheDistractorsGetThroughTheGate) {
  HandoverWorldOptions world;
  world.sequences = 1;
  const SimRun with_depth = RunOnTheWorld(world, HandoverProcessingOptions());
  const SimRun without = RunOnTheWorld(world, HandoverProcessingOptions(), false);
  EXPECT_GE(with_depth.accuracy.gate_precision, 0.95);
  EXPECT_LT(without.accuracy.gate_precision, with_depth.accuracy.gate_precision - 0.05);
}

}  // namespace
}  // namespace hoikit
