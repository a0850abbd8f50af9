// The 21-keypoint hand skeleton of MediaPipe / FreiHAND / DexYCB (DESIGN.md "Hand
// keypoints"): 0 wrist; 1-4 thumb CMC, MCP, IP, tip; 5-8 index MCP, PIP, DIP, tip;
// 9-12 middle; 13-16 ring; 17-20 pinky. Topology only: indices, parents, names, sides.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace hoikit {

inline constexpr int kNumHandKeypoints = 21;

enum HandKeypoint : int {
  kWrist = 0,
  kThumbCmc = 1,
  kThumbMcp = 2,
  kThumbIp = 3,
  kThumbTip = 4,
  kIndexMcp = 5,
  kIndexPip = 6,
  kIndexDip = 7,
  kIndexTip = 8,
  kMiddleMcp = 9,
  kMiddlePip = 10,
  kMiddleDip = 11,
  kMiddleTip = 12,
  kRingMcp = 13,
  kRingPip = 14,
  kRingDip = 15,
  kRingTip = 16,
  kPinkyMcp = 17,
  kPinkyPip = 18,
  kPinkyDip = 19,
  kPinkyTip = 20,
};

// The nearly rigid palm points: wrist and the four finger MCPs (the metacarpals move
// little against each other), used as a rigid structure by the ranging models.
inline constexpr std::array<int, 5> kPalmKeypoints = {kWrist, kIndexMcp, kMiddleMcp,
                                                      kRingMcp, kPinkyMcp};

// Parent of each keypoint in the kinematic tree (-1 for the wrist).
inline constexpr std::array<int, kNumHandKeypoints> kHandParent = {
    -1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19};

// Lower-case snake_case name, e.g. "index_pip".
std::string_view HandKeypointName(int index);

enum class HandSide { kLeft, kRight };

std::string_view HandSideName(HandSide side);  // "left" / "right"
// Parses "left" / "right" (case-sensitive); nullopt otherwise.
std::optional<HandSide> ParseHandSide(std::string_view name);

}  // namespace hoikit
