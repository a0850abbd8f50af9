#include "hoikit/pipeline/handover_processor.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hoikit/object_pose/box_keypoints.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

void HandoverProcessingOptions::Check() const {
  gate.Check();
  states.Check();
  pose.Check();
  positions.Check();
  tracks.Check();
}

HandoverProcessor::HandoverProcessor(const Camera& camera, const ObjectClasses& classes,
                                     const HandoverProcessingOptions& options)
    : camera_(camera),
      classes_(classes),
      options_(options),
      tracks_(options.tracks),
      gate_(options.gate),
      states_(options.states) {
  options_.Check();
}

std::optional<Eigen::Vector3d> HandoverProcessor::HoldDepth(
    const std::optional<Eigen::Vector3d>& point, bool from_depth, HeldDepth* held) const {
  if (!point) return point;
  if (from_depth) {
    *held = {point->z(), 0};
    return point;
  }
  if (++held->age > options_.states.hold_frames || !(point->z() > 0.0)) return point;
  return *point * (held->z / point->z());  // the same ray, at the held depth
}

HandoverFrameResult HandoverProcessor::Process(const HandoverInput& input,
                                               ObjectKeypointSource& keypoints) {
  HandoverFrameResult r;
  r.frame = input.frame;
  r.t = input.t;
  r.depth_status = input.depth_status;
  r.depth_message = input.depth_message;
  for (const ObjectObservation& o : input.objects) r.object_classes.push_back(o.class_name);
  const DepthImage* depth = input.depth ? &*input.depth : nullptr;

  // Tracks and the gate.
  const std::vector<int> tracks = tracks_.Update(input.objects);
  for (std::size_t o = 0; o < input.objects.size(); ++o) last_boxes_[tracks[o]] = input.objects[o].box;
  InteractionFrame frame;
  frame.frame = input.frame;
  frame.t = input.t;
  frame.hands = input.hands;
  frame.objects = input.objects;
  frame.depth = depth;
  r.gate = gate_.Update(frame, tracks);
  const bool gated = r.gate.decision == GateDecision::kHandObject;
  if (gated && last_boxes_.count(r.gate.track)) r.gated_box = last_boxes_.at(r.gate.track);

  // The hand: the gated one, else the best scored.
  int hand = r.gate.hand;
  for (int h = 0; hand < 0 && h < static_cast<int>(input.hands.size()); ++h) {
    if (hand < 0 || input.hands[h].score > input.hands[hand].score) hand = h;
  }
  HandCues hand_cues;
  if (hand >= 0) {
    bool from_depth = false;
    r.palm_in_cam =
        PalmInCam(camera_, input.hands[hand], depth, options_.positions, &from_depth);
    r.palm_in_cam = HoldDepth(r.palm_in_cam, from_depth, &palm_depth_);
    hand_cues = MeasureHandCues(input.hands[hand], depth, options_.gate);
  }
  const DepthSelection hand_pixels =
      hand >= 0 && depth ? HandPixels(hand_cues, options_.gate) : DepthSelection{};

  // The gated object's pose from its keypoints: the keypoint model runs only here.
  const int object = gated ? r.gate.object : -1;
  if (object >= 0) {
    const ObjectObservation& o = input.objects[object];
    const auto known = classes_.find(o.class_name);
    if (known == classes_.end()) {
      unknown_classes_.insert(o.class_name);
      r.pose_skipped = "unknown object class '" + o.class_name + "' (the class table has " +
                       ObjectClassList(classes_) + ")";
    } else {
      const std::optional<std::vector<ObjectKeypoint>> k = keypoints.Keypoints(input, object);
      if (!k || k->size() != static_cast<std::size_t>(kNumBoxKeypoints)) {
        r.pose_skipped = "no keypoints for the object";
      } else {
        const auto start = std::chrono::steady_clock::now();
        ObjectPoseRecord record{r.gate.track, o.class_name,
                                EstimateKeypointPose(camera_, BoxKeypointsInObject(known->second),
                                                     *k, options_.pose)};
        keypoint_seconds_ += SecondsSince(start);
        ++keypoint_solves_;
        r.pose = std::move(record);
      }
    }
  } else if (gated) {
    r.pose_skipped = "the gated object is not detected in this frame";
  }

  // Positions: the nearest object's distance from the palm (an object missed for a few
  // frames keeps its last centre), the held object's centre.
  for (auto& [track, centre] : centres_) ++centre.age;
  for (std::size_t o = 0; o < input.objects.size(); ++o) {
    const auto known = classes_.find(input.objects[o].class_name);
    const Eigen::Vector3d* size = known == classes_.end() ? nullptr : &known->second;
    bool from_depth = false;
    std::optional<Eigen::Vector3d> centre = ObjectCentreInCam(
        camera_, input.objects[o], size, depth, hand_pixels, options_.positions, &from_depth);
    centre = HoldDepth(centre, from_depth, &object_depths_[tracks[o]]);
    if (static_cast<int>(o) == object) {
      PoseOffset& offset = pose_offsets_[tracks[o]];
      const bool pose_ok = r.pose && r.pose->pose.ok();
      if (centre && from_depth) {
        if (pose_ok) {
          const Eigen::Vector3d d = *centre - r.pose->pose.cam_from_object.translation;
          offset.n = std::min(offset.n + 1, kOffsetFrames);
          offset.depth_minus_pose += (d - offset.depth_minus_pose) / offset.n;
        }
        r.held_object_in_cam = centre;
      } else if (pose_ok) {
        r.held_object_in_cam =
            r.pose->pose.cam_from_object.translation + offset.depth_minus_pose;
      } else {
        r.held_object_in_cam = centre;
      }
    }
    if (centre) centres_[tracks[o]] = {*centre, 0};
  }
  for (auto it = object_depths_.begin(); it != object_depths_.end();) {
    it = tracks_.tracks().count(it->first) ? std::next(it) : object_depths_.erase(it);
  }
  for (auto it = pose_offsets_.begin(); it != pose_offsets_.end();) {
    it = tracks_.tracks().count(it->first) ? std::next(it) : pose_offsets_.erase(it);
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (auto it = centres_.begin(); it != centres_.end();) {
    if (it->second.age > options_.states.hold_frames) {
      it = centres_.erase(it);
      continue;
    }
    if (r.palm_in_cam) nearest = std::min(nearest, (it->second.in_cam - *r.palm_in_cam).norm());
    ++it;
  }
  if (std::isfinite(nearest)) r.hand_object_distance_m = nearest;

  HandoverMeasurements m;
  m.hand = !input.hands.empty();
  m.gate = r.gate.decision;
  m.gated_track = r.gate.track;
  m.hand_object_distance_m = r.hand_object_distance_m;
  m.held_object_in_cam = r.held_object_in_cam;
  if (input.robot) {
    m.gripper_in_cam = input.robot->gripper_in_cam;
    m.contact = input.robot->contact;
  }
  r.step = states_.Update(input.frame, input.t, m);
  return r;
}

}  // namespace hoikit
