// Tracking a rotation sequence (seed 004 §5.2.2-5.2.3): per step the object's pose
// box_from_object from every camera's object markers, then each fingertip's pose
// object_from_finger chained through it (Eq. 5.6: cam_from_finger = cam_from_box ·
// box_from_object · object_from_finger), then the rigid-grasp solve (rigid_grasp.h).
//
// Besides every camera's PnP, the guesses of a step are the previous step's object
// pose turned by the known rotation increment about the gripper's pronation axis,
// and, for a fingertip, its previous object_from_finger (the fingers barely move on
// the object). A body seen by no camera gets no pose at that step (ok = false).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/camera/rig.h"
#include "hoikit/markers/marker_map.h"
#include "hoikit/tracking/body_pose.h"
#include "hoikit/tracking/body_views.h"
#include "hoikit/tracking/rigid_grasp.h"

namespace hoikit {

struct TrackInput {
  Rig rig;                            // intrinsics and cam_from_box of every camera
  MarkerMap object_markers;           // object frame
  MarkerMap fingertip_markers;        // with parts, finger frames
  std::vector<std::string> fingers;   // parts to track, in table order
  std::vector<StepDetections> steps;  // ascending step numbers
  double step_rotation_rad = 0.0;     // gripper rotation between consecutive steps
};

struct TrackOptions {
  BodyPoseOptions object;     // the object's solve (Eq. 5.3)
  BodyPoseOptions fingertip;  // each fingertip's solve (Eq. 5.6)
  // Gripper pronation axis in the box frame (unit) and a point on it, metres: the
  // previous step turned about it by step_rotation_rad is a guess for the next.
  Eigen::Vector3d rotation_axis_in_box = Eigen::Vector3d::UnitY();
  Eigen::Vector3d rotation_point_in_box = Eigen::Vector3d::Zero();
  bool use_rotation_guess = true;
  // After each body's solve, re-identify misread detections at the solved pose
  // (reidentify.h) and solve again when any were found.
  bool reidentify = true;
  RigidGraspOptions grasp;

  void Check() const;
};

struct StepTrack {
  int step = 0;
  std::vector<std::string> missing_cameras;  // rig cameras without an image
  int unmatched_detections = 0;  // ids in neither the object nor the fingertip map
  int reidentified = 0;          // detections re-identified (reidentify.h), all bodies
  BodyPoseResult object;         // ref_from_body = box_from_object
  // TrackInput::fingers order; object_from_finger, whose covariance includes the
  // object pose's (the finger's error against the truth contains the object's).
  std::vector<BodyPoseResult> fingers;
  // The views each solve used (for statistics): object, then one list per finger.
  std::vector<BodyView> object_views;
  std::vector<std::vector<BodyView>> finger_views;
};

struct TrackResult {
  std::vector<StepTrack> steps;
  std::vector<RigidGraspResult> grasp;  // per finger
  int ObjectStepsTracked() const;
  int FingerStepsTracked(std::size_t finger) const;
};

TrackResult TrackSequence(const TrackInput& input, const TrackOptions& options);

}  // namespace hoikit
