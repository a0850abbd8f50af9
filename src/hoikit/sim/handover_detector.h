// What the handover perception's detectors would report of a rendered handover frame
// (handover_render.h), as error models on the truth:
//
//   hand      MediaPipe-like keypoints (sim/hands_mono_detector.h's model, with the
//             small image's noise and blur), keypoints hidden behind a surface
//             (the object held, the hand's own palm) get a low score and more noise;
//             the box is the keypoints' extent grown by hand_box_pad per side, each
//             edge jittered; missed in hand_miss_probability of the frames, and when
//             its palm leaves the image;
//   objects   the box of the object's projected 3D box (clipped to the image), each
//             edge jittered by box_noise of its side; missed when less than
//             min_visible_fraction of it is seen, else with a probability growing
//             with the hidden share; scores fall with it;
//   keypoints the 9 projected box keypoints (Objectron's order) with noise of
//             keypoint_noise × the box's diagonal, confidence 0.7-1 where the
//             keypoint is seen and 0.35-0.7 (and twice the noise) where it is hidden,
//             and in outlier_probability of the detections one keypoint displaced
//             by 20-50 % of the diagonal with a confidence of 0.6-0.9.
#pragma once

#include <array>
#include <vector>

#include "hoikit/core/random.h"
#include "hoikit/interaction/observations.h"
#include "hoikit/object_pose/keypoint_pose.h"
#include "hoikit/sim/hands_mono_detector.h"
#include "hoikit/sim/handover_render.h"

namespace hoikit {

// The hand keypoint model at this image size: a palm of ~35 px, so a 0.6 px floor,
// the landmark network's 0.8 crop pixels and 0.8 px of blur contraction.
DetectorModel HandoverHandDetector();

struct HandoverDetectorOptions {
  DetectorModel hand = HandoverHandDetector();
  double hand_miss_probability = 0.02;
  double hand_box_pad = 0.12;
  double box_noise = 0.02;
  double object_miss_probability = 0.02;
  double min_visible_fraction = 0.15;
  double keypoint_noise = 0.02;
  double outlier_probability = 0.1;
  double hidden_depth_m = 0.02;  // a point this far behind the seen surface is hidden
};

struct SimulatedDetections {
  std::vector<HandObservation> hands;
  std::vector<ObjectObservation> objects;
  std::vector<std::vector<ObjectKeypoint>> object_keypoints;  // per detected object
  std::vector<int> object_ids;                                // scene index of each
};

// The true image box of an object (its projected 3D box, clipped to the image).
PixelBox TrueObjectBox(const Camera& camera, const Rigid3d& cam_from_object,
                       const Eigen::Vector3d& size_m);

SimulatedDetections DetectHandover(const HandoverScene& scene,
                                   const std::vector<Rigid3d>& objects_in_cam,
                                   const std::array<Eigen::Vector3d, kNumHandKeypoints>& hand,
                                   bool hand_visible, const HandoverRender& render,
                                   const HandoverDetectorOptions& options, Rng& rng);

}  // namespace hoikit
