#include "hoikit/sim/handover_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "hoikit/core/check.h"

namespace hoikit {

void HandoverWorldOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandoverWorldOptions, sequences, sequences >= 1);
  HOIKIT_CHECK_OPTION(HandoverWorldOptions, fps, fps >= 5.0 && fps <= 240.0);
  HOIKIT_CHECK_OPTION(HandoverWorldOptions, distractors, distractors >= 0 && distractors <= 6);
  HOIKIT_CHECK_OPTION(HandoverWorldOptions, depth_drop_probability,
                      depth_drop_probability >= 0.0 && depth_drop_probability <= 1.0);
  HOIKIT_CHECK_OPTION(HandoverWorldOptions, contact_margin_m, contact_margin_m > 0.0);
  const bool has_targets = !target_classes.empty();
  HOIKIT_CHECK_OPTION(HandoverWorldOptions, has_targets, has_targets);
  for (const std::string& name : target_classes) {
    if (!classes.count(name)) {
      ThrowUsage("HandoverWorldOptions::target_classes: unknown class '" + name +
                 "' (known: " + ObjectClassList(classes) + ")");
    }
  }
  states.Check();
}

HandoverOptions TruthStateOptions(const HandoverOptions& states, const HandoverZone& zone) {
  HandoverOptions truth = states;
  truth.zone = zone;
  truth.zone_margin_m = 0.0;
  truth.moving_speed_mps = truth.still_speed_mps;
  truth.hold_frames = 0;
  return truth;
}

namespace {

// Distance from a point to a solid box (0 inside).
double DistanceToBox(const Eigen::Vector3d& x_in_cam, const Rigid3d& cam_from_box,
                     const Eigen::Vector3d& size) {
  const Eigen::Vector3d local = cam_from_box.Inverse() * x_in_cam;
  return (local.cwiseAbs() - 0.5 * size).cwiseMax(0.0).norm();
}

}  // namespace

HandoverSequenceInfo SimulateHandoverSequence(
    const HandoverWorldOptions& options, int index,
    const std::function<void(HandoverSimFrame&&)>& on_frame) {
  options.Check();
  Rng rng(options.seed, static_cast<std::uint64_t>(index));
  HandoverSequenceInfo info;
  char name[16];
  std::snprintf(name, sizeof name, "seq%03d", index);
  info.name = name;
  info.target_class = options.target_classes[index % options.target_classes.size()];
  info.scene = MakeHandoverScene(options.classes, info.target_class, options.distractors, rng);
  const HandoverScript script(info.scene, rng);
  info.frames = static_cast<int>(std::floor(script.duration_s() * options.fps)) + 1;
  const HandoverScene& scene = info.scene;
  const Camera& camera = scene.camera;
  HandoverTracker truth_states(TruthStateOptions(options.states, scene.zone));

  for (int f = 0; f < info.frames; ++f) {
    HandoverSimFrame frame;
    frame.frame = f;
    frame.t = f / options.fps;
    Rng frame_rng(options.seed, 1000003ULL * (index + 1) + static_cast<std::uint64_t>(f));
    std::vector<Rigid3d> poses;
    for (const HandoverSceneObject& o : scene.objects) poses.push_back(o.rest);
    poses[0] = script.CamFromTarget(frame.t);
    const std::array<Eigen::Vector3d, kNumHandKeypoints> hand = script.HandKeypoints(frame.t);
    frame.palm_in_cam = script.CamFromHand(frame.t).translation;
    frame.hand_visible = frame.palm_in_cam.z() > 0.05 &&
                         camera.IsInside(camera.ImgFromCam(frame.palm_in_cam));
    const HandoverRender render =
        RenderHandoverDepth(scene, poses, hand, true, options.render, frame_rng);
    frame.detections =
        DetectHandover(scene, poses, hand, frame.hand_visible, render, options.detector, frame_rng);
    if (frame_rng.Uniform() >= options.depth_drop_probability) frame.depth = render.depth;
    frame.gripper_in_cam = script.GripperInCam(frame.t);
    frame.contact = script.Contact(frame.t);

    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      nearest = std::min(nearest, (poses[o].translation - frame.palm_in_cam).norm());
      HandoverSimObject truth;
      truth.id = scene.objects[o].id;
      truth.class_name = scene.objects[o].class_name;
      truth.box = TrueObjectBox(camera, poses[o], scene.objects[o].size_m);
      truth.visible = render.footprint_pixels[o] > 0 &&
                      render.visible_pixels[o] >=
                          options.detector.min_visible_fraction * render.footprint_pixels[o];
      truth.cam_from_object = poses[o];
      frame.objects.push_back(truth);
    }
    double gap = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& k : hand) {
      gap = std::min(gap, DistanceToBox(k, poses[0], scene.objects[0].size_m));
    }
    frame.hand_object_distance_m = nearest;
    frame.hand_object_gap_m = gap;
    const bool at_object = frame.hand_visible && gap <= options.contact_margin_m;
    frame.gate = at_object            ? GateDecision::kHandObject
                 : frame.hand_visible ? GateDecision::kHandOnly
                                      : GateDecision::kNoHand;
    frame.target = at_object ? scene.objects[0].id : -1;

    HandoverMeasurements m;
    m.hand = frame.hand_visible;
    m.gate = frame.gate;
    m.gated_track = at_object ? 0 : -1;
    if (frame.hand_visible) m.hand_object_distance_m = nearest;
    if (at_object) m.held_object_in_cam = poses[0].translation;
    m.gripper_in_cam = frame.gripper_in_cam;
    m.contact = frame.contact;
    frame.state = truth_states.Update(f, frame.t, m).state;
    on_frame(std::move(frame));
  }
  return info;
}

}  // namespace hoikit
