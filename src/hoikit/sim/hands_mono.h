// The monocular hand-ranging world of seed 000: a phone-like camera with a
// known pose, subjects whose hands differ in size, and sequences of 2D keypoints as a
// MediaPipe-like detector would report them, with exact ground truth.
//
// What a session holds:
//   test:        per subject, per true distance (palm centre to lens: 20, 30, ... 100 cm,
//                exactly), per environment (indoor, outdoor) and occlusion (without,
//                with), a sequence of frames in which the hand moves across the view
//                at that distance, turns, and articulates; the last complex_fraction
//                of every sequence's frames hold one of the "complex poses" of seed 000
//                Fig. 8 (palm tilted 45-70°, fist, pointing), so every distance and
//                condition sees the same mix of poses;
//   calibration: per subject, Algorithm 1's sequence: the hand frontal at a known
//                distance, drifting into the centre of the image (frames before it is
//                centred, and a few low-confidence ones, must be rejected);
//   fit:         other subjects at known distances 15-110 cm, palm towards the device,
//                for the SNN of §3.1 and hoikit's detector-bias estimate; a share
//                (fit_outdoor_fraction) of each fit hand's frames outdoors.
// World frame: x right, y down, z forward from the device towards the user (see
// ranging/paper_geometry.h). The user's palm faces the device: palm normal along -z.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/hand/hand_model.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/ranging/evaluation.h"
#include "hoikit/ranging/hands_mono_session.h"
#include "hoikit/ranging/session_evaluation.h"
#include "hoikit/sim/hands_mono_detector.h"

namespace hoikit {

struct HandsMonoOptions {
  std::uint64_t seed = 0;
  int subjects = 4;              // test subjects, each with a calibration sequence
  int frames_per_sequence = 20;  // per subject × distance × environment × occlusion
  std::vector<int> distances_cm = {20, 30, 40, 50, 60, 70, 80, 90, 100};
  double size_spread = 0.15;      // subject hand size uniform in 1 ± spread
  double bone_jitter = 0.03;      // relative per-bone variation within a subject
  double complex_fraction = 0.3;  // share of each test sequence in a complex pose
  int fit_subjects = 6;
  int fit_frames = 600;
  // Share of the fit frames taken outdoors (the outdoor detector), spread evenly over
  // every fit hand so each hand is seen in both environments: the per-condition
  // detector-bias fit (ranging/session_evaluation.h) then has labelled frames of each
  // condition. 0 gives the indoor-only fit of earlier releases.
  double fit_outdoor_fraction = 0.5;
  double fit_min_distance = 0.15;  // metres
  double fit_max_distance = 1.10;
  int calibration_frames = 90;
  double calibration_distance = 0.40;  // metres, lens to palm centre
  double fps = 30.0;
  // Camera: a phone's front camera, 1280 × 960, 77° horizontal field of view, mild
  // barrel distortion.
  int width = 1280;
  int height = 960;
  double focal = 800.0;
  double k1 = -0.03;
  double k2 = 0.01;
  // Device pose: world_from_cam as intrinsic z-y-x angles (rotation.h names: yaw about
  // z, pitch about y, roll about x). The phone leans back 12° (roll, optical axis up)
  // and is turned 4° to the right (pitch about y).
  EulerIntrinsicZYX device{0.0, 0.07, 0.21};
  double camera_height = 0.75;              // metres above the floor (metadata)
  DetectorModel indoor = IndoorDetector();  // also the calibration and fit frames
  DetectorModel outdoor = OutdoorDetector();
  void Check() const;
};

// The whole session, deterministic in options.seed.
HandsMonoSession SimulateHandsMono(const HandsMonoOptions& options);

// The labelled frame of a simulated frame (truth → what EvaluateRanging needs).
LabelledFrame ToLabelledFrame(const HandsMonoFrame& frame);
// The session as a ranging data set.
RangingDataset ToRangingDataset(const HandsMonoSession& session);

}  // namespace hoikit
