// A synthetic multi-view hand capture with exact ground truth: a ring of
// cameras around a table (as TACO's 12 allocentric cameras) or the 4-camera
// acquisition box of seed 004; a right and a left hand moving as in grasping and tool
// use (wrist about 15 cm/s, TACO Table 2), closing and opening; per camera a
// hardware-triggered stream stamped by its own clock (constant offset, jitter, late
// start, dropped frames); and a detector-like 2D keypoint stream: Gaussian noise,
// missing points, confidence scores, and gross errors — keypoints displaced far,
// fingers swapped, left and right hands swapped.
//
// Rig frame: the table's centre, z up, metres. Times in seconds.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/camera/rig.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/sim/held_object.h"
#include "hoikit/sync/frame_times.h"

namespace hoikit {

// The rig (sim/camera_rigs.h): the ring with num_cameras and ring_radius, or the box.
enum class RigKind { kRing, kBox };

struct HandsMultiviewOptions {
  std::uint64_t seed = 1;
  RigKind rig = RigKind::kRing;
  int num_cameras = 12;      // ring only (the box has 4)
  double ring_radius = 1.1;  // metres, ring only
  int num_frames = 300;      // true capture instants
  double fps = 30.0;
  double wrist_speed = 0.15;  // mean wrist speed, m/s (TACO Table 2)
  // Detector model.
  double noise_px = 2.0;           // Gaussian, per image axis
  double missing_fraction = 0.03;  // keypoints not detected
  double gross_fraction = 0.2;  // hand views (hand x camera x frame) with a gross error
  // A corrupted keypoint counts as a gross error when it lands further than this from
  // its true projection (pixels); closer ones are indistinguishable from noise.
  double gross_min_px = 10.0;
  // Clocks.
  double max_offset_s = 0.08;   // constant clock offsets, uniform in +-this
  double jitter_s = 0.001;      // timestamp jitter, standard deviation
  double drop_fraction = 0.01;  // frames lost
  // Cameras start up to this many frames late and stop up to this many early, at most
  // a quarter of num_frames ((num_frames - 1) / 4, so that every camera sees the
  // shared event at num_frames / 3 and most frames): 10 frames allow 2.
  int max_late_start = 5;
  // Hands driven by a hand mesh model (sim/hand_motion.h MeshHandTrajectory; the truth
  // then has each hand's shape, pose and mesh), or by the kinematic keypoint hand of
  // hand/hand_model.h (HandTrajectory) when false.
  bool mesh_hands = true;
  // The models of the left and right hands; null: hoikit's stand-in (hand/standin_hand.h).
  std::array<std::shared_ptr<const HandMeshModel>, 2> hand_models;
  // > 0 (with mesh_hands): the right hand holds a sphere of this radius, metres
  // (sim/held_object.h).
  double held_object_radius = 0.0;
  // How the right hand holds it: closed on it (kFingers: fingertips and pads on its
  // surface, as in a grasp), or only touching its nearest vertex (kTouch).
  HeldObjectGrip held_object_grip = HeldObjectGrip::kFingers;
  // kFingers: the open hand's palm to the sphere, metres; < 0: chosen so that most
  // fingertips touch it (GraspOptions::palm_gap_m).
  double grasp_palm_gap_m = -1.0;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// Per keypoint of a hand view: what the detector's output is.
enum class ViewLabel : char {
  kGood = '.',
  kNotSeen = '-',     // outside the image, behind the camera or not detected
  kDisplaced = 'd',   // moved far (a wrong detection)
  kFingerSwap = 'f',  // another finger's keypoint
  kHandSwap = 'h',    // the other hand's keypoint
};

struct CameraCapture {
  FrameTimes times;                      // camera frame numbers and stamps
  std::vector<KeypointFrame> keypoints;  // one per captured frame
  // Per captured frame, per side (0 left, 1 right): 21 labels (ViewLabel chars).
  std::vector<std::array<std::string, 2>> labels;
  double offset_s = 0.0;     // the clock's constant offset
  int first_true_frame = 0;  // camera frame f is true frame f + first_true_frame
};

struct HandsMultiviewWorld {
  HandsMultiviewOptions options;
  Rig rig;
  std::vector<double> true_time;  // per true frame, seconds
  // Per true frame, per side (0 left, 1 right): the 21 keypoints in the rig frame.
  std::vector<std::array<std::array<Eigen::Vector3d, kNumHandKeypoints>, 2>> truth;
  // With mesh_hands: the models used (left, right) and per true frame and side the
  // true parameters (45 axis-angles, HandPoseSpace{}; the keypoints above are theirs).
  std::array<std::shared_ptr<const HandMeshModel>, 2> hand_models;
  std::vector<std::array<HandMeshParameters, 2>> mesh_truth;
  std::optional<HeldObject> held_object;  // with held_object_radius
  std::vector<CameraCapture> cameras;         // in rig order
  std::map<std::string, double> event_times;  // a flash, in each camera's clock
};

HandsMultiviewWorld MakeHandsMultiviewWorld(const HandsMultiviewOptions& options);

}  // namespace hoikit
