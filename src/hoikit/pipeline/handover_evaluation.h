// The handover stage's results against a simulated session's ground truth
// (io/handover/truth_jsonl.h), frame by frame:
//
//   state_accuracy   share of frames whose state is the true one;
//   transitions      each true state change matched to the nearest estimated change
//                    between the same two states within ±window_frames; latency =
//                    |estimated frame − true frame|, mean and max over the matched;
//                    missed (no match) and spurious (estimated changes left over);
//   gate_recall      share of the truly hand–object frames the gate passes with the
//                    true object (its box overlapping the true target's, IoU ≥ 0.3);
//   gate_precision   share of the gate's hand–object frames that are truly hand–object
//                    with that object (a distractor let through counts against it);
//   pose             on frames with a keypoint pose of the true target: ADD-S
//                    (metrics/pose_error.h, the box's surface points) over the box's
//                    diameter, and how often the 1σ scalars cover the errors.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <vector>

#include "hoikit/interaction/handover_state.h"
#include "hoikit/io/handover/results_jsonl.h"
#include "hoikit/io/handover/truth_jsonl.h"
#include "hoikit/metrics/pose_error.h"
#include "hoikit/object_pose/object_classes.h"

namespace hoikit {

struct TransitionLatency {
  int transitions = 0;  // true state changes
  int matched = 0;
  int missed = 0;
  int spurious = 0;
  double mean_frames = 0.0;
  int max_frames = 0;
};

struct HandoverPoseAccuracy {
  int poses = 0;
  double mean_adds_fraction = 0.0;    // ADD-S / diameter
  double median_adds_fraction = 0.0;
  double adds_below_10pct = 0.0;      // ADD-S-0.1d accuracy
  double mean_rotation_error_deg = 0.0;
  double mean_translation_error_mm = 0.0;
  double rotation_covered = 0.0;      // error <= 1σ
  double translation_covered = 0.0;
  int ambiguous = 0;
};

struct HandoverAccuracy {
  int frames = 0;        // with a truth line
  int unmatched_frames = 0;  // results without a truth line
  double state_accuracy = 0.0;
  std::array<int, kNumHandoverStates> state_frames{};   // true frames per state
  std::array<int, kNumHandoverStates> state_correct{};
  TransitionLatency latency;
  int gate_truth_frames = 0;
  int gate_frames = 0;
  int gate_true_positives = 0;
  double gate_recall = 0.0;
  double gate_precision = 0.0;
  HandoverPoseAccuracy pose;
};

class HandoverEvaluation {
 public:
  explicit HandoverEvaluation(const ObjectClasses& classes, int window_frames = 15);
  void AddSequence(const std::vector<HandoverFrameResult>& results,
                   const std::vector<HandoverTruth>& truth);
  HandoverAccuracy Result() const;

 private:
  ObjectClasses classes_;
  int window_;
  HandoverAccuracy sums_;
  int state_correct_ = 0;
  std::vector<int> latencies_;
  std::vector<double> adds_;
  double rotation_error_sum_ = 0.0, translation_error_sum_ = 0.0;
  int rotation_covered_ = 0, translation_covered_ = 0;
  std::map<std::string, std::unique_ptr<ObjectModelPoints>> models_;  // by class
};

}  // namespace hoikit
