#include "hoikit/pipeline/handover_evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "hoikit/core/median.h"
#include "hoikit/object_pose/box_keypoints.h"

namespace hoikit {
namespace {

struct Change {
  int index;  // frame index in the sequence
  HandoverState from, to;
};

template <typename States>
std::vector<Change> Changes(const States& states) {
  std::vector<Change> changes;
  for (std::size_t i = 1; i < states.size(); ++i) {
    if (states[i] != states[i - 1]) {
      changes.push_back({static_cast<int>(i), states[i - 1], states[i]});
    }
  }
  return changes;
}

const TruthObject* Target(const HandoverTruth& truth) {
  for (const TruthObject& o : truth.objects) {
    if (o.id == truth.target) return &o;
  }
  return nullptr;
}

}  // namespace

HandoverEvaluation::HandoverEvaluation(const ObjectClasses& classes, int window_frames)
    : classes_(classes), window_(window_frames) {}

void HandoverEvaluation::AddSequence(const std::vector<HandoverFrameResult>& results,
                                     const std::vector<HandoverTruth>& truth) {
  std::map<std::int64_t, const HandoverTruth*> by_frame;
  for (const HandoverTruth& t : truth) by_frame[t.frame] = &t;
  std::vector<HandoverState> estimated, actual;
  for (const HandoverFrameResult& r : results) {
    const auto it = by_frame.find(r.frame);
    if (it == by_frame.end()) {
      ++sums_.unmatched_frames;
      continue;
    }
    const HandoverTruth& t = *it->second;
    ++sums_.frames;
    estimated.push_back(r.step.state);
    actual.push_back(t.state);
    ++sums_.state_frames[static_cast<int>(t.state)];
    if (r.step.state == t.state) {
      ++state_correct_;
      ++sums_.state_correct[static_cast<int>(t.state)];
    }
    // The gate, with its object.
    const bool truly = t.gate == GateDecision::kHandObject;
    const bool gated = r.gate.decision == GateDecision::kHandObject;
    const TruthObject* target = Target(t);
    const bool same_object = gated && truly && target && r.gated_box &&
                             IntersectionOverUnion(*r.gated_box, target->box) >= 0.3;
    sums_.gate_truth_frames += truly;
    sums_.gate_frames += gated;
    sums_.gate_true_positives += same_object;
    // The pose of the true target.
    if (!same_object || !r.pose || !r.pose->pose.ok()) continue;
    const auto size = classes_.find(target->class_name);
    if (size == classes_.end()) continue;
    auto model = models_.find(target->class_name);
    if (model == models_.end()) {
      model = models_
                  .emplace(target->class_name,
                           std::make_unique<ObjectModelPoints>(BoxSurfacePoints(size->second)))
                  .first;
    }
    const KeypointPose& p = r.pose->pose;
    const ObjectPose est{p.cam_from_object.RotationMatrix(), p.cam_from_object.translation};
    const ObjectPose gt{target->cam_from_object.RotationMatrix(),
                        target->cam_from_object.translation};
    const double diameter = size->second.norm();
    adds_.push_back(AddSError(est, gt, *model->second) / diameter);
    const double rotation = RotationErrorRad(est.rotation, gt.rotation);
    const double translation = TranslationError(est.translation, gt.translation);
    rotation_error_sum_ += rotation;
    translation_error_sum_ += translation;
    rotation_covered_ += rotation <= p.rotation_sigma_rad;
    translation_covered_ += translation <= p.translation_sigma_m;
    sums_.pose.ambiguous += p.ambiguous;
  }
  // Transitions: each true change to its nearest estimated change between the same
  // states within the window.
  const std::vector<Change> true_changes = Changes(actual);
  const std::vector<Change> estimated_changes = Changes(estimated);
  std::vector<bool> used(estimated_changes.size(), false);
  for (const Change& c : true_changes) {
    ++sums_.latency.transitions;
    int best = -1;
    for (std::size_t e = 0; e < estimated_changes.size(); ++e) {
      const Change& ec = estimated_changes[e];
      if (used[e] || ec.from != c.from || ec.to != c.to) continue;
      const int d = std::abs(ec.index - c.index);
      if (d <= window_ && (best < 0 || d < std::abs(estimated_changes[best].index - c.index))) {
        best = static_cast<int>(e);
      }
    }
    if (best < 0) {
      ++sums_.latency.missed;
      continue;
    }
    used[best] = true;
    ++sums_.latency.matched;
    latencies_.push_back(std::abs(estimated_changes[best].index - c.index));
  }
  sums_.latency.spurious += static_cast<int>(std::count(used.begin(), used.end(), false));
}

HandoverAccuracy HandoverEvaluation::Result() const {
  HandoverAccuracy a = sums_;
  if (a.frames > 0) a.state_accuracy = static_cast<double>(state_correct_) / a.frames;
  if (!latencies_.empty()) {
    double sum = 0.0;
    for (const int l : latencies_) sum += l;
    a.latency.mean_frames = sum / latencies_.size();
    a.latency.max_frames = *std::max_element(latencies_.begin(), latencies_.end());
  }
  a.gate_recall = a.gate_truth_frames > 0
                      ? static_cast<double>(a.gate_true_positives) / a.gate_truth_frames
                      : 0.0;
  a.gate_precision =
      a.gate_frames > 0 ? static_cast<double>(a.gate_true_positives) / a.gate_frames : 0.0;
  HandoverPoseAccuracy& p = a.pose;
  p.poses = static_cast<int>(adds_.size());
  if (p.poses > 0) {
    double sum = 0.0;
    int below = 0;
    for (const double v : adds_) {
      sum += v;
      below += v < 0.1;
    }
    p.mean_adds_fraction = sum / p.poses;
    p.median_adds_fraction = Median(adds_);
    p.adds_below_10pct = static_cast<double>(below) / p.poses;
    p.mean_rotation_error_deg = rotation_error_sum_ / p.poses * 180.0 / std::numbers::pi;
    p.mean_translation_error_mm = translation_error_sum_ / p.poses * 1e3;
    p.rotation_covered = static_cast<double>(rotation_covered_) / p.poses;
    p.translation_covered = static_cast<double>(translation_covered_) / p.poses;
  }
  return a;
}

}  // namespace hoikit
