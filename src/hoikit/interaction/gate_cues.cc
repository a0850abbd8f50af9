#include "hoikit/interaction/gate_cues.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hoikit/core/check.h"
#include "hoikit/interaction/hand_mask.h"

namespace hoikit {

void GateOptions::Check() const {
  HOIKIT_CHECK_OPTION(GateOptions, min_overlap, min_overlap >= 0.0 && min_overlap <= 1.0);
  HOIKIT_CHECK_OPTION(GateOptions, overlap_frames, overlap_frames >= 1);
  HOIKIT_CHECK_OPTION(GateOptions, depth_proximity_m, depth_proximity_m >= 0.0);
  HOIKIT_CHECK_OPTION(GateOptions, depth_release_m, depth_release_m >= 0.0);
  HOIKIT_CHECK_OPTION(GateOptions, hand_thickness_m, hand_thickness_m >= 0.0);
  HOIKIT_CHECK_OPTION(GateOptions, object_near_quantile,
                      object_near_quantile >= 0.0 && object_near_quantile <= 0.5);
  HOIKIT_CHECK_OPTION(GateOptions, object_far_quantile,
                      object_far_quantile >= 0.5 && object_far_quantile <= 1.0);
  HOIKIT_CHECK_OPTION(GateOptions, reach_fraction, reach_fraction >= 0.0);
  HOIKIT_CHECK_OPTION(GateOptions, min_keypoints_in_reach,
                      min_keypoints_in_reach >= 0 && min_keypoints_in_reach <= 21);
  HOIKIT_CHECK_OPTION(GateOptions, min_keypoint_score,
                      min_keypoint_score >= 0.0 && min_keypoint_score <= 1.0);
  HOIKIT_CHECK_OPTION(GateOptions, reach_keypoint_score,
                      reach_keypoint_score >= 0.0 && reach_keypoint_score <= 1.0);
  HOIKIT_CHECK_OPTION(GateOptions, max_area_ratio, max_area_ratio > 0.0);
  HOIKIT_CHECK_OPTION(GateOptions, on_frames, on_frames >= 1);
  HOIKIT_CHECK_OPTION(GateOptions, off_frames, off_frames >= 1);
  HOIKIT_CHECK_OPTION(GateOptions, hold_frames, hold_frames >= 0);
  depth.Check();
}

namespace {

// Depth at the hand's confident keypoints; its box when fewer than 3 have depth.
DepthSummary HandDepth(const HandObservation& hand, const DepthImage& depth,
                       const GateOptions& options) {
  std::vector<double> samples;
  int holes = 0;
  for (const Keypoint2D& k : hand.keypoints) {
    if (k.score < options.min_keypoint_score) continue;
    const std::optional<double> z = DepthAtPixel(depth, k.pixel, 1);
    if (z) {
      samples.push_back(*z);
    } else {
      ++holes;
    }
  }
  if (samples.size() >= 3) return SummariseDepths(std::move(samples), holes, options.depth);
  return DepthOfBox(depth, hand.box, options.depth);
}

}  // namespace

HandCues MeasureHandCues(const HandObservation& hand, const DepthImage* depth,
                         const GateOptions& options) {
  HandCues cues;
  if (depth == nullptr || depth->empty()) return cues;
  cues.mask = HandMaskOf(hand, options.min_keypoint_score);
  cues.around = HandMaskOf(hand, options.min_keypoint_score, 0.75);
  cues.depth = HandDepth(hand, *depth, options);
  return cues;
}

DepthSelection HandPixels(const HandCues& hand_cues, const GateOptions& options,
                          bool around) {
  DepthSelection pixels{&hand_cues.mask};
  if (around) pixels.within = &hand_cues.around;
  if (hand_cues.depth.ok) {
    pixels.near_m = hand_cues.depth.near_m - options.hand_thickness_m;
    pixels.far_m = hand_cues.depth.far_m + 2.0 * options.hand_thickness_m;
  }
  return pixels;
}

PairCues MeasurePairCues(const HandObservation& hand, const HandCues& hand_cues,
                         const ObjectObservation& object, const DepthImage* depth,
                         const GateOptions& options) {
  PairCues cues;
  cues.overlap = CoveredFraction(object.box, hand.box);
  const double hand_area = hand.box.Area();
  cues.area_ratio = hand_area > 0.0 ? object.box.Area() / hand_area : 0.0;
  const PixelBox reach = object.box.Expanded(options.reach_fraction);
  std::vector<double> reach_depths;
  int reach_holes = 0;
  for (const Keypoint2D& k : hand.keypoints) {
    if (k.score < options.reach_keypoint_score || !reach.Contains(k.pixel)) continue;
    ++cues.keypoints_in_reach;
    if (k.score >= options.min_keypoint_score) {
      if (depth == nullptr || depth->empty()) continue;
      if (const std::optional<double> z = DepthAtPixel(*depth, k.pixel, 1)) {
        reach_depths.push_back(*z);
      } else {
        ++reach_holes;
      }
    }
  }
  cues.geometry_ok = cues.keypoints_in_reach >= options.min_keypoints_in_reach &&
                     hand_area > 0.0 && cues.area_ratio <= options.max_area_ratio;

  if (depth == nullptr || depth->empty()) {
    cues.depth_note = "no depth image";
  } else {
    cues.hand_depth = reach_depths.size() >= 2
                          ? SummariseDepths(std::move(reach_depths), reach_holes, options.depth)
                          : hand_cues.depth;
    // The object's own pixels: not the hand's, unless seen well behind (or in front of)
    // the hand's depth range.
    BoxDepthOptions object_depth = options.depth;
    object_depth.near_quantile = options.object_near_quantile;
    object_depth.far_quantile = options.object_far_quantile;
    cues.object_depth = DepthOfBox(*depth, object.box, object_depth,
                                   HandPixels(hand_cues, options, true), false);
    if (!cues.object_depth.ok) {
      cues.object_depth =
          DepthOfBox(*depth, object.box, object_depth, HandPixels(hand_cues, options), false);
    }
    if (!cues.hand_depth.ok) {
      cues.depth_note = "too few valid depth pixels on the hand";
    } else if (!cues.object_depth.ok) {
      cues.depth_note = "too few valid depth pixels of the object outside the hand";
    } else {
      const DepthSummary& h = cues.hand_depth;
      const DepthSummary& o = cues.object_depth;
      const double gap =
          options.depth_test == DepthTest::kMedian
              ? std::abs(h.median_m - o.median_m)
              : std::max(0.0, std::max(h.near_m, o.near_m) -
                                  std::min(h.far_m + options.hand_thickness_m, o.far_m));
      cues.depth_gap_m = gap;
      cues.depth = gap <= options.depth_proximity_m ? DepthCue::kClose : DepthCue::kFar;
    }
  }
  return cues;
}

std::string DescribePairCues(const PairCues& cues, const std::string& class_name,
                             const GateOptions& options) {
  char text[320];
  std::string depth;
  if (cues.depth_gap_m) {
    char d[128];
    std::snprintf(d, sizeof d, "depth gap %.3f m %s %.3f%s", *cues.depth_gap_m,
                  cues.depth == DepthCue::kClose ? "<=" : ">", options.depth_proximity_m,
                  cues.depth_held ? " (held: the object is hidden or the frame has no depth)"
                                  : "");
    depth = d;
  } else {
    depth = cues.depth_note + (options.require_depth ? " (required)" : " (not used)");
  }
  std::snprintf(text, sizeof text,
                "%s#%d: overlap %.2f for %d frames (%s), %s, %d keypoints in reach (%s): %s",
                class_name.c_str(), cues.track, cues.overlap, cues.overlap_frames,
                cues.overlap_ok ? "met" : "not met", depth.c_str(),
                cues.keypoints_in_reach, cues.geometry_ok ? "met" : "not met",
                cues.on ? (cues.raw ? "hand-object" : "hand-object, switching off")
                        : (cues.raw ? "hand only, switching on" : "hand only"));
  return text;
}

}  // namespace hoikit
