// The seed of one image of a simulated box session (`hoikit simulate box`): a distinct
// noise stream per (kind, camera, index), kind 1 = calibration view, 2 = capture step,
// so any image can be re-rendered alone with the same noise (the acquisition's
// simulated cameras do, pipeline/acquire_sim_cameras.cc).
#pragma once

#include <cstdint>

namespace hoikit {

std::uint64_t BoxImageSeed(std::uint64_t seed, int kind, int camera, int index);

}  // namespace hoikit
