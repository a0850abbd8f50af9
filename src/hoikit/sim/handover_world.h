// Simulated handover sequences (handover_scene.h) frame by frame, with what the
// detectors report (handover_detector.h), the aligned depth (handover_render.h), the
// robot's stream, and the ground truth:
//
//   gate     hand_object while some hand keypoint is within contact_margin_m of the
//            target's box (the hand is at the object: reaching it, holding it, letting
//            go of it), hand_only while the palm is in view, else no_hand;
//   state    interaction/handover_tracker.h's rules applied to the true quantities with
//            its filter switched off (no zone margin, no speed band, no hold): the
//            palm-to-nearest-object distance, the gate above, the target's windowed
//            speed and zone, the gripper's contact signal.
//
// Deterministic in (seed, sequence index): the same seed gives the same frames.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/interaction/handover_tracker.h"
#include "hoikit/sim/handover_detector.h"
#include "hoikit/sim/handover_render.h"
#include "hoikit/sim/handover_scene.h"

namespace hoikit {

struct HandoverWorldOptions {
  std::uint64_t seed = 0;
  int sequences = 3;
  double fps = 30.0;
  int distractors = 3;
  // The target of sequence i is target_classes[i % size].
  std::vector<std::string> target_classes = {"cup", "bottle", "box", "mug", "can"};
  double depth_drop_probability = 0.01;  // frames the depth camera delivers nothing
  double contact_margin_m = 0.02;        // the true gate's reach
  HandoverOptions states;                // the thresholds of the true states
  HandoverDetectorOptions detector;
  HandoverRenderOptions render;
  ObjectClasses classes = DefaultObjectClasses();

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandoverSimObject {
  int id = 0;
  std::string class_name;
  PixelBox box;  // true image box
  bool visible = false;
  Rigid3d cam_from_object;
};

struct HandoverSimFrame {
  std::int64_t frame = 0;
  double t = 0.0;
  SimulatedDetections detections;
  std::optional<DepthImage> depth;  // nullopt: a dropped depth frame
  Eigen::Vector3d gripper_in_cam = Eigen::Vector3d::Zero();
  bool contact = false;
  // Ground truth.
  HandoverState state = HandoverState::kIdle;
  GateDecision gate = GateDecision::kNoHand;
  int target = -1;  // 0 (the target's id) while the gate is hand_object
  bool hand_visible = false;
  Eigen::Vector3d palm_in_cam = Eigen::Vector3d::Zero();
  double hand_object_distance_m = 0.0;  // palm centre to the nearest object centre
  double hand_object_gap_m = 0.0;       // nearest hand keypoint to the target's box
  std::vector<HandoverSimObject> objects;
};

struct HandoverSequenceInfo {
  std::string name;  // "seq000", ...
  std::string target_class;
  int frames = 0;
  HandoverScene scene;
};

// Simulates sequence `index`, handing each frame to `on_frame` in order.
HandoverSequenceInfo SimulateHandoverSequence(
    const HandoverWorldOptions& options, int index,
    const std::function<void(HandoverSimFrame&&)>& on_frame);

// The truth states' options: `states` with its filter off and the scene's zone.
HandoverOptions TruthStateOptions(const HandoverOptions& states, const HandoverZone& zone);

}  // namespace hoikit
