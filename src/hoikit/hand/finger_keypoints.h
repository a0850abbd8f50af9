// Each finger's keypoints in hoikit's 21-keypoint skeleton (skeleton.h).
#pragma once

#include <array>

#include "hoikit/hand/skeleton.h"

namespace hoikit {

// The first keypoint of each finger (0 thumb .. 4 pinky): the thumb's CMC, the fingers'
// MCPs; the finger's other three keypoints follow it (base + 1 .. base + 3, the tip last).
inline constexpr std::array<int, 5> kFingerBaseKeypoint = {kThumbCmc, kIndexMcp, kMiddleMcp,
                                                           kRingMcp, kPinkyMcp};

}  // namespace hoikit
