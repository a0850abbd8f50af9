// A monocular hand-ranging session with its exact truth, in memory: the camera and
// its pose, per subject a calibration sequence (seed 000 Algorithm 1), the test frames
// at known distances and the fit frames (§3.1), each frame with the keypoints a
// detector reported and what was really there. `hoikit simulate hands-mono` builds one
// (sim/hands_mono.h); io/ranging/hands_mono_files.h stores it and reads it back as a
// RangingDataset (session_evaluation.h).
//
// Camera frame: OpenCV's (x right, y down, z forward), metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/ranging/evaluation.h"

namespace hoikit {

struct HandsMonoTruth {
  std::string sequence;  // e.g. "s1_d40_outdoor_occ"
  int subject = 0;  // test subjects 0 .. subjects-1; fit hands subjects, subjects+1, ...
  FrameCondition condition;
  std::string pose;  // "open", "relaxed", "fist", "pointing"
  bool complex = false;
  double distance = 0.0;  // metres, lens to palm centre
  Eigen::Vector3d palm_in_cam = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kNumHandKeypoints> keypoints_in_cam;
  double noise_px = 0.0;      // σ of the palm keypoints' detector noise (per coordinate)
  std::vector<int> occluded;  // keypoint indices the occluder hides
  // The noise every keypoint really got (sim/hands_mono_detector.h DetectedHand):
  // image pixels per coordinate, 0 for a position without information; world
  // landmarks' σ in the true hand's metres.
  std::array<double, kNumHandKeypoints> keypoint_noise_px{};
  std::array<double, kNumHandKeypoints> world_noise_m{};
  double palm_tilt = 0.0;  // radians between palm normal and the line of sight
};

struct HandsMonoFrame {
  KeypointFrame keypoints;
  HandsMonoTruth truth;
};

struct HandsMonoSubject {
  int id = 0;
  HandSide side = HandSide::kRight;
  double size = 1.0;                        // hand size relative to the average
  std::vector<HandsMonoFrame> calibration;  // Algorithm 1's sequence
};

struct HandsMonoSession {
  // How it was made (recorded in session.json).
  std::uint64_t seed = 0;
  std::vector<int> distances_cm;  // the test distances
  int frames_per_sequence = 0;    // per subject x distance x environment x occlusion

  Camera camera;
  EulerIntrinsicZYX device;           // world_from_cam
  double camera_height = 0.0;         // metres above the floor (metadata)
  double calibration_distance = 0.0;  // metres, Algorithm 1's known distance
  std::vector<HandsMonoSubject> subjects;
  std::vector<HandsMonoFrame> test;
  std::vector<HandsMonoFrame> fit;
};

}  // namespace hoikit
