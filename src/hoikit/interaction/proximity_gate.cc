#include "hoikit/interaction/proximity_gate.h"

#include <set>

namespace hoikit {

std::string_view GateDecisionName(GateDecision decision) {
  switch (decision) {
    case GateDecision::kNoHand:
      return "no_hand";
    case GateDecision::kHandOnly:
      return "hand_only";
    case GateDecision::kHandObject:
      return "hand_object";
  }
  return "unknown";
}

ProximityGate::ProximityGate(const GateOptions& options) : options_(options) {
  options_.Check();
}

GateResult ProximityGate::Update(const InteractionFrame& frame,
                                 const std::vector<int>& tracks) {
  GateResult result;
  std::set<Key> seen;
  for (int h = 0; h < static_cast<int>(frame.hands.size()); ++h) {
    const HandObservation& hand = frame.hands[h];
    const HandCues hand_cues = frame.objects.empty()
                                   ? HandCues{}
                                   : MeasureHandCues(hand, frame.depth, options_);
    for (int o = 0; o < static_cast<int>(frame.objects.size()); ++o) {
      PairCues cues =
          MeasurePairCues(hand, hand_cues, frame.objects[o], frame.depth, options_);
      cues.hand = h;
      cues.object = o;
      cues.track = tracks[o];
      const Key key(static_cast<int>(hand.side), tracks[o]);
      seen.insert(key);
      PairState& state = states_[key];
      state.missing = 0;
      const bool overlapping = cues.overlap >= options_.min_overlap;
      state.overlap_run = overlapping ? state.overlap_run + 1 : 0;
      cues.overlap_frames = state.overlap_run;
      const bool no_image = frame.depth == nullptr || frame.depth->empty();
      if (no_image && state.depth != DepthCue::kUnknown) {
        cues.depth = state.depth;
        cues.depth_gap_m = state.depth_gap_m;
        cues.depth_held = true;
      } else if (cues.depth != DepthCue::kUnknown) {
        state.depth = cues.depth;
        state.depth_gap_m = *cues.depth_gap_m;
      }
      cues.depth_ok = cues.depth == DepthCue::kClose ||
                      (cues.depth == DepthCue::kUnknown && !options_.require_depth);
      cues.overlap_ok = state.overlap_run >= options_.overlap_frames;
      // The overlap's persistence and the other cues' run are counted side by side, so
      // the gate switches on at the overlap's overlap_frames-th frame when the depth
      // and the geometry have been met for on_frames by then. Once on, it stays on
      // while the boxes overlap and the depth gap stays within depth_release_m (or
      // cannot be measured): a holding or releasing hand hides its own keypoints
      // behind the object, so the geometric cue only switches on, and the depth
      // threshold has hysteresis like the approach distances.
      const bool met = overlapping && cues.depth_ok && cues.geometry_ok;
      const bool depth_keeps =
          cues.depth_ok || (cues.depth_gap_m && *cues.depth_gap_m <= options_.depth_release_m);
      // (depth_ok already holds within depth_proximity_m, so a release below it is moot)
      const bool keep = overlapping && depth_keeps;
      state.met_run = met ? state.met_run + 1 : 0;
      cues.raw = state.on ? keep : met && cues.overlap_ok;
      state.unmet_run = state.on && !keep ? state.unmet_run + 1 : 0;
      if (!state.on && cues.overlap_ok && state.met_run >= options_.on_frames) {
        state.on = true;
      } else if (state.on && state.unmet_run >= options_.off_frames) {
        state.on = false;
        state.unmet_run = 0;
      }
      cues.on = state.on;
      if (cues.overlap > 0.0 || cues.on) {
        result.reasons.push_back(
            DescribePairCues(cues, frame.objects[o].class_name, options_));
      }
      result.pairs.push_back(std::move(cues));
    }
  }
  // Pairs not seen in this frame keep their state for hold_frames frames.
  const PairState* held = nullptr;
  int held_track = -1;
  for (auto it = states_.begin(); it != states_.end();) {
    if (seen.count(it->first)) {
      ++it;
      continue;
    }
    if (++it->second.missing > options_.hold_frames) {
      it = states_.erase(it);
      continue;
    }
    if (it->second.on && held == nullptr) {
      held = &it->second;
      held_track = it->first.second;
      result.reasons.push_back("track " + std::to_string(held_track) +
                               ": not detected in this frame, held for " +
                               std::to_string(it->second.missing) + " of " +
                               std::to_string(options_.hold_frames) + " frames");
    }
    ++it;
  }
  const PairCues* best = nullptr;
  for (const PairCues& cues : result.pairs) {
    if (cues.on && (best == nullptr || cues.overlap > best->overlap)) best = &cues;
  }
  if (best != nullptr) {
    result.decision = GateDecision::kHandObject;
    result.hand = best->hand;
    result.object = best->object;
    result.track = best->track;
  } else if (held != nullptr) {
    result.decision = GateDecision::kHandObject;
    result.track = held_track;
  } else {
    result.decision = frame.hands.empty() ? GateDecision::kNoHand : GateDecision::kHandOnly;
  }
  return result;
}

}  // namespace hoikit
