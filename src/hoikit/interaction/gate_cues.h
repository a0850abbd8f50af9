// The cues of seed 002 §3's hand–object proximity test for one hand and one object in
// one frame (the gate, proximity_gate.h, adds their persistence and hysteresis):
//
//   overlap   the share of the object's box the hand's box covers (the paper's
//             "intersection of bounding boxes"), against min_overlap;
//   depth     the paper's depth proximity ("the depth of both the hand and object is
//             within close range (less than 0.5 cm)"). The paper does not say which
//             depths; a hand holding an object wraps around it, so their median
//             depths differ by up to the object's radius even in contact. hoikit
//             compares depth intervals (DepthTest::kInterval, default): the hand's is
//             [near, far] of the depth at its confident keypoints, the object's that
//             of the pixels of its box the hand does not cover (hand_mask.h), or
//             covers but that lie outside the hand's depth range (seen between or
//             behind its fingers): its own surface, not the hand in front of it. A depth image shows the hand's
//             front; its body extends hand_thickness_m behind, so the hand's interval
//             is [near, far + hand_thickness_m]: a finger lying on the object's front
//             then has a gap of ~0, not its thickness. The gap between the two
//             intervals is 0 when they overlap. The object's interval is its
//             interquartile range (object_near_quantile, object_far_quantile): another
//             object in front of it in the image must not pull its near end forward.
//             Where the hand and the object meet is what matters (a box's far side is
//             deeper than the face a finger lies on): the object's pixels around the
//             hand (HandCues::around) are used when there are enough. kMedian compares the two medians, the
//             literal reading. The hand's interval comes from its keypoints within
//             the object's reach (see geometry) when at least two have depth: a hand
//             reaching in depth spans more than the object, and only where they meet
//             in the image does their depth say whether they touch. No depth image, or too few valid pixels (an object the
//             hand hides entirely): the cue is unknown and does not veto (unless
//             require_depth); in a frame without a depth image the gate keeps the
//             pair's last known depth verdict;
//   geometry  the hand reaches the object: at least min_keypoints_in_reach hand
//             keypoints (of score >= reach_keypoint_score, see there) inside the object's box grown by reach_fraction, and an
//             object box no larger than max_area_ratio hand boxes (a table or a
//             person is not handed over).
#pragma once

#include <optional>
#include <string>

#include "hoikit/interaction/box_depth.h"
#include "hoikit/interaction/pixel_mask.h"
#include "hoikit/interaction/observations.h"

namespace hoikit {

enum class DepthTest { kInterval, kMedian };

struct GateOptions {
  double min_overlap = 0.05;  // covered share of the object's box, [0, 1]
  // The overlap must have persisted this many consecutive frames (this one included).
  int overlap_frames = 3;
  // Seed 002's depth proximity: "less than 0.5 cm". Metres. Real sensors need more
  // (docs/handover.md "Depth proximity").
  double depth_proximity_m = 0.005;
  // Hysteresis of the depth cue: a pair that is on stays on up to this gap (metres;
  // depth_proximity_m when that is larger). A hand in contact measures gaps of a few millimetres on
  // either side of the proximity from depth noise alone; without this band such a
  // grasp would flicker off.
  double depth_release_m = 0.02;
  DepthTest depth_test = DepthTest::kInterval;
  // How far the hand extends behind the surface the depth camera sees of it (a
  // finger's thickness), metres.
  double hand_thickness_m = 0.02;
  // The object's depth interval: these quantiles of its own pixels.
  double object_near_quantile = 0.25;
  double object_far_quantile = 0.75;
  bool require_depth = false;  // true: a frame without usable depth never gates
  double reach_fraction = 0.15;  // object box grown by this share of its size per side
  int min_keypoints_in_reach = 2;
  double min_keypoint_score = 0.5;  // hand keypoints below this are not used for depth
  // The geometric cue counts hand keypoints down to this score: a keypoint that the
  // object hides (a finger behind it) gets a low score from the hand detector, and
  // lying inside the object's box it is itself a sign that the hand reaches the
  // object. Their pixels are less sure, so the depth cue does not sample them.
  double reach_keypoint_score = 0.1;
  double max_area_ratio = 4.0;      // object box area / hand box area
  // Hysteresis: this many consecutive frames with every cue met switch the gate on,
  // this many without switch it off.
  int on_frames = 2;
  int off_frames = 3;
  // A hand or object missing from the detections keeps its gate state this long.
  int hold_frames = 5;
  BoxDepthOptions depth;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

enum class DepthCue { kClose, kFar, kUnknown };

struct PairCues {
  int hand = -1;    // index in the frame's hands
  int object = -1;  // index in the frame's objects
  int track = -1;   // the object's track id
  double overlap = 0.0;
  int overlap_frames = 0;  // filled in by the gate
  DepthCue depth = DepthCue::kUnknown;
  std::optional<double> depth_gap_m;  // with depth (or held: depth_held)
  bool depth_held = false;            // the verdict of an earlier frame (see above)
  std::string depth_note;             // why the depth cue is unknown
  DepthSummary hand_depth, object_depth;
  int keypoints_in_reach = 0;
  double area_ratio = 0.0;
  bool overlap_ok = false;  // overlap >= min_overlap for overlap_frames frames
  bool depth_ok = false;    // close, or unknown and not required
  bool geometry_ok = false;
  bool raw = false;  // every cue met in this frame
  bool on = false;   // the gate's state for this pair after hysteresis
};

// What the pairs of one hand share: the pixels it covers and its depth interval.
struct HandCues {
  PixelMask mask;       // the hand's pixels (hand_mask.h)
  PixelMask around;     // and those around it: the mask 3x as wide
  DepthSummary depth;   // ok = false without a depth image
};
HandCues MeasureHandCues(const HandObservation& hand, const DepthImage* depth,
                         const GateOptions& options);
// The hand's pixels to leave out of an object's depth: its mask, where the depth lies
// within [near - hand_thickness, far + 2 hand_thickness] of the hand's interval (the
// whole mask when the hand has no depth). `around`: only the pixels around the hand.
DepthSelection HandPixels(const HandCues& hand_cues, const GateOptions& options,
                          bool around = false);

// The cues of one frame (overlap_frames, overlap_ok, depth_ok, depth_held, raw and on
// are left to the gate).
PairCues MeasurePairCues(const HandObservation& hand, const HandCues& hand_cues,
                         const ObjectObservation& object, const DepthImage* depth,
                         const GateOptions& options);

// "cup#3: overlap 0.42 for 5 frames, depth gap 0.000 m, 6 keypoints in reach: on".
std::string DescribePairCues(const PairCues& cues, const std::string& class_name,
                             const GateOptions& options);

}  // namespace hoikit
