// A kinematic 21-keypoint hand for synthesis: a subject's shape (palm layout and
// phalanx lengths, scaled per subject) and an articulation (flexion, abduction) give
// the keypoints in the hand frame.
//
// Hand frame (right hand): origin at the palm centre (centroid of kPalmKeypoints), +y
// distal (wrist towards the middle MCP), +x towards the thumb side, +z = x × y out of
// the palm (palmar normal). A left hand is the mirror image through x = 0, so its +x
// points to the little-finger side and +z is still palmar. Metres, radians.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>

#include "hoikit/hand/skeleton.h"

namespace hoikit {

struct HandShape {
  // Palm keypoints (wrist, index/middle/ring/pinky MCP) and thumb CMC of a right hand,
  // metres, in a wrist-origin frame with the axes of the hand frame.
  std::array<Eigen::Vector3d, kNumHandKeypoints> rest;  // only palm + thumb CMC used
  // Segment lengths, metres: [finger 0..4 = thumb..pinky][segment 0..2]; for the thumb
  // CMC→MCP, MCP→IP, IP→tip; for fingers MCP→PIP, PIP→DIP, DIP→tip.
  std::array<std::array<double, 3>, 5> segment;
  double size = 1.0;  // overall scale against the average adult hand
};

// The average adult hand (keypoints at joint centres; wrist→middle MCP ≈ 88 mm, index
// MCP→pinky MCP ≈ 58 mm, middle finger ≈ 95 mm).
HandShape AverageHandShape();

// A subject: the average hand scaled by `size` (e.g. 0.85-1.15 for ±15 %), each length
// perturbed independently by a relative `bone_jitter` (standard deviation);
// `normal` draws standard normal numbers (the caller's seeded generator).
HandShape SubjectHandShape(double size, double bone_jitter,
                           const std::function<double()>& normal);

struct HandArticulation {
  // Per finger (0 thumb .. 4 pinky): abduction in the palm plane (radians, positive
  // towards the thumb side), and flexion of the three joints (radians, positive towards
  // the palm). For the thumb the joints are CMC, MCP, IP.
  std::array<double, 5> abduction{};
  std::array<std::array<double, 3>, 5> flexion{};
};

enum class HandPosePreset { kOpen, kRelaxed, kFist, kPointing };

// A preset articulation plus small random variation (radians, standard deviation).
HandArticulation PresetArticulation(HandPosePreset preset, double jitter,
                                    const std::function<double()>& normal);

// The 21 keypoints in the hand frame (origin at the palm centre), metres.
std::array<Eigen::Vector3d, kNumHandKeypoints> HandKeypointsInHand(
    const HandShape& shape, const HandArticulation& articulation, HandSide side);

// Palm centre of 21 keypoints: the centroid of kPalmKeypoints.
Eigen::Vector3d PalmCentre(const std::array<Eigen::Vector3d, kNumHandKeypoints>& points);

}  // namespace hoikit
