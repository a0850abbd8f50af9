#include "hoikit/sim/handover_scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hoikit {
namespace {

// Minimum-jerk progress of a movement from t0 to t1 at time t: 0 before, 1 after.
double MinimumJerk(double t, double t0, double t1) {
  const double s = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

HandArticulation Blend(const HandArticulation& a, const HandArticulation& b, double w) {
  HandArticulation out;
  for (int f = 0; f < 5; ++f) {
    out.abduction[f] = (1 - w) * a.abduction[f] + w * b.abduction[f];
    for (int j = 0; j < 3; ++j) {
      out.flexion[f][j] = (1 - w) * a.flexion[f][j] + w * b.flexion[f][j];
    }
  }
  return out;
}

// An object standing upright (Objectron +y up = camera -y) on the table, turned by
// `yaw` about the vertical.
Rigid3d Upright(const Eigen::Vector3d& centre, double yaw) {
  const Eigen::Matrix3d flip = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return Rigid3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix() * flip,
                 centre);
}

// The hand frame (x thumb side, y distal, z palmar) from its palmar and thumb-side
// directions in the camera frame.
Eigen::Matrix3d HandAxes(const Eigen::Vector3d& palmar, const Eigen::Vector3d& thumb) {
  const Eigen::Vector3d z = palmar.normalized();
  const Eigen::Vector3d x = (thumb - thumb.dot(z) * z).normalized();
  Eigen::Matrix3d r;
  r << x, z.cross(x), z;
  return r;
}

}  // namespace

Camera HandoverCamera() {
  return Camera::Pinhole(CameraModel::kOpenCV, 424, 240, 305.0, 305.0, 211.5, 119.5);
}

HandoverZone HandoverSceneZone() {
  HandoverZone zone;
  zone.min_m = Eigen::Vector3d(-0.12, -0.16, 0.38);
  zone.max_m = Eigen::Vector3d(0.12, 0.02, 0.62);
  return zone;
}

HandoverScene MakeHandoverScene(const ObjectClasses& classes, const std::string& target_class,
                                int distractors, Rng& rng) {
  HandoverScene scene;
  scene.camera = HandoverCamera();
  scene.zone = HandoverSceneZone();
  const auto place = [&](int id, const std::string& name, double x, double z) {
    HandoverSceneObject o;
    o.id = id;
    o.class_name = name;
    o.size_m = classes.at(name);
    o.rest = Upright(Eigen::Vector3d(x, scene.table_y_m - 0.5 * o.size_m.y(), z),
                     rng.Uniform(-0.6, 0.6));
    scene.objects.push_back(o);
  };
  place(0, target_class, rng.Uniform(0.06, 0.12), rng.Uniform(0.58, 0.64));
  std::vector<std::string> names;
  for (const auto& [name, size] : classes) {
    if (size.maxCoeff() < 0.25) names.push_back(name);  // small enough for the table
  }
  // Distractors spread across the part of the view the hand passes, far behind it.
  for (int d = 0; d < distractors; ++d) {
    const double lane = distractors > 1 ? static_cast<double>(d) / (distractors - 1) : 0.5;
    const double z = rng.Uniform(1.02, 1.2);
    const double u = 90.0 + lane * 220.0 + rng.Uniform(-15.0, 15.0);  // pixels
    place(d + 1, names[rng.Below(static_cast<int>(names.size()))],
          (u - scene.camera.cx()) / scene.camera.fx() * z, z);
  }
  return scene;
}

HandoverScript::HandoverScript(const HandoverScene& scene, Rng& rng) {
  const auto vary = [&](double seconds) { return seconds * rng.Uniform(0.85, 1.15); };
  const auto normal = [&rng] { return rng.Normal(); };
  shape_ = SubjectHandShape(rng.Uniform(0.9, 1.1), 0.03, normal);
  relaxed_ = PresetArticulation(HandPosePreset::kRelaxed, 0.03, normal);
  open_ = PresetArticulation(HandPosePreset::kOpen, 0.03, normal);
  grip_ = Blend(open_, PresetArticulation(HandPosePreset::kFist, 0.03, normal), 0.45);
  for (double& p : tremor_phase_) p = rng.Uniform(0.0, 2.0 * std::numbers::pi);

  // Key poses. Waiting: fingers up, palm away from the camera, left of the view.
  const Eigen::Vector3d rest(-0.25 + rng.Uniform(-0.02, 0.02), -0.03 + rng.Uniform(-0.02, 0.02),
                             0.50 + rng.Uniform(-0.03, 0.03));
  const Eigen::Matrix3d waiting = HandAxes({0.2, 0.0, 1.0}, {0.9, 0.4, 0.0});
  hand_rest_ = Rigid3d(waiting, rest);
  hand_outside_ = Rigid3d(waiting, rest + Eigen::Vector3d(-0.32, 0.05, 0.0));
  // Grasping the target from its left front: the palm on the box's side face that
  // looks most towards the hand (-x -z), thumb up, the finger joints 1 cm off the face
  // (a finger's half thickness), the fingers curling round the face's edge.
  const HandoverSceneObject& target = scene.objects.front();
  target_rest_ = target.rest;
  const Eigen::Matrix3d object_axes = target.rest.RotationMatrix();
  const Eigen::Vector3d towards_hand = Eigen::Vector3d(-0.707, 0.0, -0.707);
  int face = 0;
  double best = -2.0;
  for (const int axis : {0, 2}) {  // the vertical faces: object x and z
    for (const double sign : {-1.0, 1.0}) {
      const double score = sign * object_axes.col(axis).dot(towards_hand);
      if (score > best) {
        best = score;
        face = sign > 0 ? axis + 1 : -(axis + 1);
      }
    }
  }
  const int axis = std::abs(face) - 1;
  const Eigen::Vector3d face_normal = (face > 0 ? 1.0 : -1.0) * object_axes.col(axis);
  const Eigen::Vector3d palm = target.rest.translation +
                               face_normal * (0.5 * target.size_m[axis] + 0.011) +
                               Eigen::Vector3d(0.0, -0.1 * target.size_m.y(), 0.0);
  hand_grasp_ = Rigid3d(HandAxes(-face_normal, {0.0, -1.0, 0.0}), palm);
  hand_from_target_ = hand_grasp_.Inverse() * target_rest_;
  target_offer_ = Upright(Eigen::Vector3d(rng.Uniform(-0.04, 0.04), rng.Uniform(-0.09, -0.04),
                                          rng.Uniform(0.46, 0.52)),
                          rng.Uniform(-0.3, 0.3));
  target_away_ = Upright(Eigen::Vector3d(0.36, -0.12, 0.46), 0.0);
  gripper_offset_ = Eigen::Vector3d(0.045, -0.01, 0.0);
  gripper_start_ = Eigen::Vector3d(0.42, -0.28, 0.40);

  // Timeline.
  enter_end_ = vary(0.7);
  reach_start_ = enter_end_ + vary(0.8);
  reach_end_ = reach_start_ + vary(1.15);
  close_end_ = reach_end_ + 0.3;
  carry_end_ = close_end_ + vary(1.4);
  gripper_start_t_ = carry_end_ + vary(0.4);
  gripper_arrive_ = gripper_start_t_ + vary(0.8);
  contact_ = gripper_arrive_ + 0.15;
  open_start_ = contact_ + vary(0.5);
  open_end_ = open_start_ + 0.3;
  withdraw_end_ = open_end_ + vary(1.15);
  away_start_ = open_end_ + vary(0.5);
  away_end_ = away_start_ + vary(1.0);
  end_ = std::max(withdraw_end_, away_end_) + vary(1.0);
}

Rigid3d HandoverScript::CamFromHand(double t) const {
  Rigid3d pose;
  if (t < enter_end_) {
    pose = Interpolate(hand_outside_, hand_rest_, MinimumJerk(t, 0.0, enter_end_));
  } else if (t < reach_end_) {
    pose = Interpolate(hand_rest_, hand_grasp_, MinimumJerk(t, reach_start_, reach_end_));
  } else if (t < open_end_) {
    pose = CamFromTarget(t) * hand_from_target_.Inverse();
  } else {
    const Rigid3d released = CamFromTarget(open_end_) * hand_from_target_.Inverse();
    pose = Interpolate(released, hand_rest_, MinimumJerk(t, open_end_, withdraw_end_));
  }
  // Tremor: ~1 mm at 4-6 Hz, and a slow sway while waiting.
  Eigen::Vector3d tremor;
  for (int a = 0; a < 3; ++a) {
    tremor[a] = 0.001 * std::sin(2.0 * std::numbers::pi * (4.0 + a) * t + tremor_phase_[a]);
  }
  const double waiting = t < reach_start_ || t > withdraw_end_ ? 1.0 : 0.0;
  tremor += waiting * 0.008 *
            Eigen::Vector3d(std::sin(1.9 * t + tremor_phase_[0]), std::sin(1.3 * t), 0.0);
  pose.translation += tremor;
  return pose;
}

Rigid3d HandoverScript::CamFromTarget(double t) const {
  if (t < reach_end_) return target_rest_;
  if (t < close_end_) return target_rest_;
  if (t < carry_end_) {
    // The object follows the hand: lifted on a path through a point above the middle.
    const double s = MinimumJerk(t, close_end_, carry_end_);
    Rigid3d pose = Interpolate(target_rest_, target_offer_, s);
    pose.translation.y() -= 0.06 * std::sin(std::numbers::pi * s);
    return pose;
  }
  if (t < away_start_) return target_offer_;
  return Interpolate(target_offer_, target_away_, MinimumJerk(t, away_start_, away_end_));
}

Eigen::Vector3d HandoverScript::GripperInCam(double t) const {
  const Eigen::Vector3d at_target = CamFromTarget(t).translation + gripper_offset_;
  if (t >= gripper_arrive_) return at_target;
  const double s = MinimumJerk(t, gripper_start_t_, gripper_arrive_);
  return (1.0 - s) * gripper_start_ + s * (target_offer_.translation + gripper_offset_);
}

HandArticulation HandoverScript::ArticulationAt(double t) const {
  if (t < reach_start_) return relaxed_;
  if (t < reach_end_) {
    const double opened = reach_start_ + 0.7 * (reach_end_ - reach_start_);
    return Blend(relaxed_, open_, MinimumJerk(t, reach_start_, opened));
  }
  if (t < close_end_) return Blend(open_, grip_, MinimumJerk(t, reach_end_, close_end_));
  if (t < open_start_) return grip_;
  if (t < open_end_) return Blend(grip_, open_, MinimumJerk(t, open_start_, open_end_));
  return Blend(open_, relaxed_, MinimumJerk(t, open_end_, withdraw_end_));
}

std::array<Eigen::Vector3d, kNumHandKeypoints> HandoverScript::HandKeypoints(double t) const {
  const Rigid3d cam_from_hand = CamFromHand(t);
  std::array<Eigen::Vector3d, kNumHandKeypoints> points =
      HandKeypointsInHand(shape_, ArticulationAt(t), HandSide::kRight);
  for (Eigen::Vector3d& p : points) p = cam_from_hand * p;
  return points;
}

}  // namespace hoikit
