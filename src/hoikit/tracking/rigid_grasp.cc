#include "hoikit/tracking/rigid_grasp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hoikit/core/check.h"

namespace hoikit {

void RigidGraspOptions::Check() const { solve.Check(); }

RigidGraspResult SolveRigidGrasp(const std::string& finger,
                                 const std::vector<int>& step_numbers,
                                 const std::vector<std::vector<BodyView>>& views,
                                 const std::vector<BodyPoseResult>& per_step,
                                 const RigidGraspOptions& options) {
  options.Check();
  RigidGraspResult result;
  result.finger = finger;
  result.rigid = std::find(options.spring_fingers.begin(), options.spring_fingers.end(),
                           finger) == options.spring_fingers.end();
  std::vector<BodyView> all;
  std::vector<Rigid3d> guesses;
  for (std::size_t s = 0; s < views.size(); ++s) {
    // Only steps whose object pose exists contribute views (the caller leaves the
    // others empty); the joint solve selects its own inliers.
    bool any = false;
    for (const BodyView& view : views[s]) {
      any = any || !view.markers.empty();
      all.push_back(view);
    }
    result.steps_used += any;
    if (s < per_step.size() && per_step[s].ok)
      guesses.push_back(per_step[s].ref_from_body);
  }
  BodyPoseOptions solve = options.solve;
  solve.per_camera_candidates = guesses.empty();
  result.joint = EstimateBodyPose(all, guesses, solve);
  if (!result.joint.ok) return result;
  double rot_sq = 0.0, trans_sq = 0.0;
  for (std::size_t s = 0; s < per_step.size() && s < step_numbers.size(); ++s) {
    if (!per_step[s].ok) continue;
    const double rot =
        RotationDistance(per_step[s].ref_from_body, result.joint.ref_from_body) * 180.0 /
        std::numbers::pi;
    const double trans =
        TranslationDistance(per_step[s].ref_from_body, result.joint.ref_from_body) * 1e3;
    result.steps.push_back(step_numbers[s]);
    result.rot_dev_deg.push_back(rot);
    result.trans_dev_mm.push_back(trans);
    result.rot_dev_deg_max = std::max(result.rot_dev_deg_max, rot);
    result.trans_dev_mm_max = std::max(result.trans_dev_mm_max, trans);
    rot_sq += rot * rot;
    trans_sq += trans * trans;
  }
  if (!result.steps.empty()) {
    const double n = static_cast<double>(result.steps.size());
    result.rot_dev_deg_rms = std::sqrt(rot_sq / n);
    result.trans_dev_mm_rms = std::sqrt(trans_sq / n);
  }
  return result;
}

}  // namespace hoikit
