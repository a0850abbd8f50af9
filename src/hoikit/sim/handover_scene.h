// The handover world of seed 002's human-to-robot handover, as a script in time: a
// RealSense D415-like camera (its 424 × 240 colour mode, depth aligned to it) looks
// across a table; a right hand waits at the left of the view, reaches for the target
// object on the table, closes on it, carries it into the handover zone and holds it
// there; the robot's gripper comes in from the right, closes on it (contact), the
// hand opens and withdraws, and the gripper takes the object away. Distractor objects
// stand on the far part of the table (at least 0.38 m behind the hand's path), where
// they overlap the hand in the image but not in depth.
//
// Frames: the camera frame (OpenCV: x right, y down, z forward) is the world frame;
// metres, seconds. Objects are boxes in Objectron's frame (+y up, so cam_from_object
// maps +y to -y), resting upright on the table (surface at y = table_y_m).
// Motions are minimum-jerk between key poses, with a 1 mm physiological tremor.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/core/random.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/hand/hand_model.h"
#include "hoikit/interaction/handover_state.h"
#include "hoikit/object_pose/object_classes.h"

namespace hoikit {

struct HandoverSceneObject {
  int id = 0;
  std::string class_name;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // box extents (x, y, z)
  Rigid3d rest;                                      // cam_from_object on the table
};

struct HandoverScene {
  Camera camera;
  double table_y_m = 0.15;   // table surface (camera y, down)
  double table_near_z_m = 0.30, table_far_z_m = 1.45;
  double wall_z_m = 1.60;
  HandoverZone zone;
  std::vector<HandoverSceneObject> objects;  // objects[0] is the target
};

// The default camera: 424 × 240, f = 305 px (69.6° × 42.9°), no distortion.
Camera HandoverCamera();
// The default zone in front of the camera, above the table.
HandoverZone HandoverSceneZone();

// A scene for one sequence: the target of `target_class` and `distractors` other
// objects of random classes from `classes`, placed from `rng`.
HandoverScene MakeHandoverScene(const ObjectClasses& classes, const std::string& target_class,
                                int distractors, Rng& rng);

// The choreography of one sequence, drawn from `rng` (durations vary by ±15 %).
class HandoverScript {
 public:
  HandoverScript(const HandoverScene& scene, Rng& rng);

  double duration_s() const { return end_; }
  // The 21 hand keypoints (camera frame, metres) at time t.
  std::array<Eigen::Vector3d, kNumHandKeypoints> HandKeypoints(double t) const;
  Rigid3d CamFromHand(double t) const;
  Rigid3d CamFromTarget(double t) const;
  Eigen::Vector3d GripperInCam(double t) const;  // the gripper's tool centre point
  bool Contact(double t) const { return t >= contact_; }
  // Times of the key moments, for tests: reach start, contact, release start.
  double reach_start() const { return reach_start_; }
  double contact_time() const { return contact_; }
  double open_start() const { return open_start_; }

 private:
  HandArticulation ArticulationAt(double t) const;

  HandShape shape_;
  HandArticulation relaxed_, open_, grip_;
  Rigid3d hand_outside_, hand_rest_, hand_grasp_, hand_from_target_;
  Rigid3d target_rest_, target_offer_, target_away_;
  Eigen::Vector3d gripper_start_, gripper_offset_;
  double enter_end_ = 0, reach_start_ = 0, reach_end_ = 0, close_end_ = 0, carry_end_ = 0;
  double gripper_start_t_ = 0, gripper_arrive_ = 0, contact_ = 0, open_start_ = 0;
  double open_end_ = 0, withdraw_end_ = 0, away_start_ = 0, away_end_ = 0, end_ = 0;
  double tremor_phase_[3] = {0, 0, 0};
};

}  // namespace hoikit
