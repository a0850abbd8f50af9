// One frame of the handover perception of seed 002 (pipeline/handover_stage.h runs it
// over a session): object tracks, the proximity gate, the object's pose from its 9
// keypoints when (and only when) the gate lets the object through, the hand's and the
// objects' positions, and the handover state with its events.
//
// Positions come from the depth image; a frame without it, or an object the hand
// hides, keeps the last depth for a few frames. The held object's position for the
// offer (zone, stillness) is taken from the depth image when the frame has one (interaction/scene_positions.h: steadier than a
// keypoint pose's depth), else from the keypoint pose's translation, else from the
// object's known size. The two differ by a bias (the depth image sees the object's
// front beside the hand; 1-2 cm on the simulator): the pose's translation is shifted
// by the mean difference of the frames that had both (the last kOffsetFrames), so
// that a hand hiding the object does not make its position jump between the sources,
// a false speed that breaks the offer's stillness. An object whose class is not in the class table is still gated
// (the gate needs only boxes) but gets no pose; the reason says which class and which
// classes there are.
#pragma once

#include <map>
#include <set>
#include <string>

#include "hoikit/camera/camera.h"
#include "hoikit/interaction/gate_cues.h"
#include "hoikit/interaction/handover_tracker.h"
#include "hoikit/interaction/object_tracks.h"
#include "hoikit/interaction/proximity_gate.h"
#include "hoikit/interaction/scene_positions.h"
#include "hoikit/io/handover/results_jsonl.h"
#include "hoikit/object_pose/keypoint_pose.h"
#include "hoikit/object_pose/object_classes.h"
#include "hoikit/pipeline/handover_inputs.h"

namespace hoikit {

struct HandoverProcessingOptions {
  GateOptions gate;
  HandoverOptions states;
  KeypointPoseOptions pose;
  ScenePositionOptions positions;
  ObjectTrackerOptions tracks;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

class HandoverProcessor {
 public:
  HandoverProcessor(const Camera& camera, const ObjectClasses& classes,
                    const HandoverProcessingOptions& options);
  HandoverFrameResult Process(const HandoverInput& input, ObjectKeypointSource& keypoints);

  int keypoint_solves() const { return keypoint_solves_; }
  double keypoint_seconds() const { return keypoint_seconds_; }  // in EstimateKeypointPose
  // Classes met that the table does not have (each reported once by the caller).
  const std::set<std::string>& unknown_classes() const { return unknown_classes_; }

 private:
  struct HeldDepth;
  // `point` (from the depth image, or from a size when !from_depth) with the held
  // depth when it is not from the depth image and the held one is recent.
  std::optional<Eigen::Vector3d> HoldDepth(const std::optional<Eigen::Vector3d>& point,
                                           bool from_depth, HeldDepth* held) const;

  Camera camera_;
  ObjectClasses classes_;
  HandoverProcessingOptions options_;
  ObjectTracker tracks_;
  ProximityGate gate_;
  HandoverTracker states_;
  std::map<int, PixelBox> last_boxes_;  // per track
  struct Centre {
    Eigen::Vector3d in_cam;
    int age = 0;  // frames since measured
  };
  std::map<int, Centre> centres_;  // per track, held for states.hold_frames
  // The last depth the depth image gave (metres) and its age in frames: a frame
  // without depth (or an object the hand hides) keeps it for states.hold_frames, on the
  // ray of its current pixel, rather than the coarse size-based range.
  struct HeldDepth {
    double z = 0.0;
    int age = 1 << 20;
  };
  // Per track: the mean of (depth centre - pose translation) over the frames with both.
  static constexpr int kOffsetFrames = 30;
  struct PoseOffset {
    Eigen::Vector3d depth_minus_pose = Eigen::Vector3d::Zero();
    int n = 0;
  };
  std::map<int, PoseOffset> pose_offsets_;
  HeldDepth palm_depth_;
  std::map<int, HeldDepth> object_depths_;  // per track
  int keypoint_solves_ = 0;
  double keypoint_seconds_ = 0.0;
  std::set<std::string> unknown_classes_;
};

}  // namespace hoikit
