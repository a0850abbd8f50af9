// The rigid-grasp solve: during a rotation sequence the fingers other than
// the spring-loaded thumb do not move on the object, so one object_from_finger for
// all steps is solved jointly from every step's observations (Eq. 5.6 summed over the
// steps, each view chained through that step's object pose). How far the per-step
// estimates lie from it is a quality figure of the per-step tracking (and, for the
// thumb, the size of its spring's motion).
#pragma once

#include <string>
#include <vector>

#include "hoikit/tracking/body_pose.h"

namespace hoikit {

struct RigidGraspOptions {
  BodyPoseOptions solve;  // per_camera_candidates is ignored: per-step poses seed it
  // Fingers that move on the object (their joint pose is still computed and reported
  // but they are not `rigid`).
  std::vector<std::string> spring_fingers = {"thumb"};

  void Check() const;
};

struct RigidGraspResult {
  std::string finger;
  bool rigid = false;    // not a spring finger
  BodyPoseResult joint;  // ref_from_body = object_from_finger for every step
  int steps_used = 0;    // steps with observations in the joint solve
  // Per-step estimates against the joint one, over the steps that have both.
  std::vector<int> steps;            // step numbers compared
  std::vector<double> rot_dev_deg;   // per compared step
  std::vector<double> trans_dev_mm;  // per compared step
  double rot_dev_deg_max = 0.0, rot_dev_deg_rms = 0.0;
  double trans_dev_mm_max = 0.0, trans_dev_mm_rms = 0.0;
};

// `views[s]`: step s's views of the finger (cam_from_ref = cam_from_object at s), and
// `per_step[s]` its per-step estimate at that step (ok == false when none).
RigidGraspResult SolveRigidGrasp(const std::string& finger,
                                 const std::vector<int>& step_numbers,
                                 const std::vector<std::vector<BodyView>>& views,
                                 const std::vector<BodyPoseResult>& per_step,
                                 const RigidGraspOptions& options);

}  // namespace hoikit
