#include "hoikit/tracking/track_sequence.h"

#include <algorithm>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/tracking/reidentify.h"

namespace hoikit {
namespace {

// The rigid motion of one gripper step: rotation by `angle` about the axis through
// `point` (box frame).
Rigid3d StepMotion(const TrackOptions& options, double angle) {
  const Eigen::Quaterniond r(
      Eigen::AngleAxisd(angle, options.rotation_axis_in_box.normalized()));
  return Rigid3d(r, options.rotation_point_in_box - r * options.rotation_point_in_box);
}

// Re-solves a body from its re-identified detections when any were found.
void Reidentify(const TrackInput& input, const StepDetections& detections,
                const MarkerMap& map, const Rigid3d& box_from_ref,
                const BodyPoseOptions& options, std::vector<BodyView>* views,
                BodyPoseResult* result, int* count) {
  if (!result->ok) return;
  ReidentifyResult r = ReidentifyMarkers(input.rig, detections, map, box_from_ref,
                                         result->ref_from_body, options.outlier_px);
  if (r.reidentified == 0) return;
  BodyPoseOptions again = options;
  again.per_camera_candidates = false;
  BodyPoseResult solved = EstimateBodyPose(r.views, {result->ref_from_body}, again);
  if (!solved.ok) return;
  *count += r.reidentified;
  *views = std::move(r.views);
  *result = std::move(solved);
}

// Adds the object pose's uncertainty to a fingertip's: its observations fix
// box_from_finger, so an object error (w, dt) (body_pose.h's perturbation, box
// frame) moves object_from_finger = box_from_object^-1 box_from_finger by
// (-R^T w, -R^T dt + [t]x R^T w) to first order, R = box_from_object's rotation and
// t = object_from_finger's translation.
void AddObjectCovariance(const BodyPoseResult& object, BodyPoseResult* finger) {
  if (!object.has_covariance() || !finger->has_covariance()) return;
  const Eigen::Matrix3d rt = object.ref_from_body.rotation.toRotationMatrix().transpose();
  const Eigen::Vector3d t = finger->ref_from_body.translation;
  Eigen::Matrix3d t_cross;
  t_cross << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  a.topLeftCorner<3, 3>() = -rt;
  a.bottomLeftCorner<3, 3>() = t_cross * rt;
  a.bottomRightCorner<3, 3>() = -rt;
  finger->covariance += a * object.covariance * a.transpose();
}

}  // namespace

void TrackOptions::Check() const {
  object.Check();
  fingertip.Check();
  grasp.Check();
  const double axis_norm = rotation_axis_in_box.norm();
  HOIKIT_CHECK_OPTION(TrackOptions, axis_norm,
                      std::isfinite(axis_norm) && axis_norm > 1e-9);
  const double point_norm = rotation_point_in_box.norm();
  HOIKIT_CHECK_OPTION(TrackOptions, point_norm, std::isfinite(point_norm));
}

int TrackResult::ObjectStepsTracked() const {
  return static_cast<int>(std::count_if(steps.begin(), steps.end(),
                                        [](const StepTrack& s) { return s.object.ok; }));
}

int TrackResult::FingerStepsTracked(std::size_t finger) const {
  return static_cast<int>(
      std::count_if(steps.begin(), steps.end(), [&](const StepTrack& s) {
        return finger < s.fingers.size() && s.fingers[finger].ok;
      }));
}

TrackResult TrackSequence(const TrackInput& input, const TrackOptions& options) {
  options.Check();
  TrackResult result;
  result.steps.reserve(input.steps.size());  // `previous` points into it
  std::vector<MarkerMap> finger_maps;
  for (const std::string& finger : input.fingers) {
    finger_maps.push_back(input.fingertip_markers.Part(finger));
  }
  const Rigid3d identity;
  const StepTrack* previous = nullptr;
  int previous_step = 0;
  for (const StepDetections& detections : input.steps) {
    StepTrack& track = result.steps.emplace_back();
    track.step = detections.step;
    for (std::size_t i = 0; i < input.rig.cameras.size(); ++i) {
      if (i >= detections.cameras.size() || !detections.cameras[i].has_value()) {
        track.missing_cameras.push_back(input.rig.cameras[i].name);
      }
    }
    track.unmatched_detections = CountUnmatchedDetections(
        detections, {&input.object_markers, &input.fingertip_markers});

    // Object, Eq. 5.3 (ref = box).
    std::vector<Rigid3d> guesses;
    if (options.use_rotation_guess && previous != nullptr && previous->object.ok) {
      const double angle = input.step_rotation_rad * (detections.step - previous_step);
      guesses.push_back(StepMotion(options, angle) * previous->object.ref_from_body);
    }
    track.object_views =
        MakeBodyViews(input.rig, detections, input.object_markers, identity);
    track.object = EstimateBodyPose(track.object_views, guesses, options.object);
    if (options.reidentify) {
      Reidentify(input, detections, input.object_markers, identity, options.object,
                 &track.object_views, &track.object, &track.reidentified);
    }

    // Fingertips, Eq. 5.6 (ref = object), only where the object has a pose.
    track.fingers.resize(input.fingers.size());
    track.finger_views.resize(input.fingers.size());
    for (std::size_t f = 0; f < input.fingers.size(); ++f) {
      if (!track.object.ok) {
        track.fingers[f].failure = "no object pose at this step";
        continue;
      }
      track.finger_views[f] = MakeBodyViews(input.rig, detections, finger_maps[f],
                                            track.object.ref_from_body);
      std::vector<Rigid3d> finger_guesses;
      if (previous != nullptr && previous->fingers[f].ok) {
        finger_guesses.push_back(previous->fingers[f].ref_from_body);
      }
      track.fingers[f] =
          EstimateBodyPose(track.finger_views[f], finger_guesses, options.fingertip);
      if (options.reidentify) {
        Reidentify(input, detections, finger_maps[f], track.object.ref_from_body,
                   options.fingertip, &track.finger_views[f], &track.fingers[f],
                   &track.reidentified);
      }
      AddObjectCovariance(track.object, &track.fingers[f]);
    }
    if (track.object.ok) {
      previous = &track;
      previous_step = detections.step;
    }
  }

  // Joint rigid-grasp solve per finger over every step.
  std::vector<int> step_numbers;
  for (const StepTrack& s : result.steps) step_numbers.push_back(s.step);
  for (std::size_t f = 0; f < input.fingers.size(); ++f) {
    std::vector<std::vector<BodyView>> views;
    std::vector<BodyPoseResult> per_step;
    for (const StepTrack& s : result.steps) {
      views.push_back(s.finger_views[f]);
      per_step.push_back(s.fingers[f]);
    }
    result.grasp.push_back(
        SolveRigidGrasp(input.fingers[f], step_numbers, views, per_step, options.grasp));
  }
  return result;
}

}  // namespace hoikit
