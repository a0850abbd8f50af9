// Seed 002 §3's hand–object proximity gate: per frame, whether to run only the hand
// model or the unified hand–object model (and the object keypoint network, whose
// keypoints give the object's pose), with the reasons. Per hand and object track the
// gate keeps the run of frames with overlapping boxes (the paper's "overlaps persist
// for a set number of frames") and an on/off state with hysteresis over the cues of
// gate_cues.h: on once the overlap has persisted overlap_frames frames and every cue
// has been met for the last on_frames of them (counted side by side, not one after
// the other); off after off_frames consecutive frames in which the boxes no longer
// overlap or the depth gap exceeds depth_release_m (hysteresis) (the geometric cue only switches on: a hand that
// holds or lets go of an object hides its keypoints behind it); a pair whose hand or object is missing from the detections
// keeps its state for hold_frames frames. When several pairs are on, the one seen in
// this frame with the largest overlap is the decision's.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hoikit/interaction/gate_cues.h"
#include "hoikit/interaction/observations.h"

namespace hoikit {

enum class GateDecision { kNoHand, kHandOnly, kHandObject };
std::string_view GateDecisionName(GateDecision decision);  // "no_hand", "hand_only", ...

struct GateResult {
  GateDecision decision = GateDecision::kNoHand;
  int hand = -1;    // hand_object: index of the hand in the frame (-1: held, not seen)
  int object = -1;  // hand_object: index of the object in the frame (-1: held, not seen)
  int track = -1;   // hand_object: the object's track id
  std::vector<PairCues> pairs;       // every hand × object pair of the frame
  std::vector<std::string> reasons;  // one line per pair with overlapping boxes or on
};

class ProximityGate {
 public:
  explicit ProximityGate(const GateOptions& options = {});
  // `tracks[i]` is the track id of frame.objects[i] (object_tracks.h).
  GateResult Update(const InteractionFrame& frame, const std::vector<int>& tracks);
  const GateOptions& options() const { return options_; }

 private:
  struct PairState {
    DepthCue depth = DepthCue::kUnknown;  // the last known depth verdict
    double depth_gap_m = 0.0;
    int overlap_run = 0;
    int met_run = 0;
    int unmet_run = 0;
    int missing = 0;
    bool on = false;
  };
  using Key = std::pair<int, int>;  // (hand side, track)
  GateOptions options_;
  std::map<Key, PairState> states_;
};

}  // namespace hoikit
