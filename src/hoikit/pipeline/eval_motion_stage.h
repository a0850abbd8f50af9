// The eval motion stage (`hoikit eval motion`): the motion-forecasting errors of
// seed 003 §F, Eq. 12 (metrics/motion_error.h), per predicted horizon and their mean
// over the horizons, from predicted and true sequences (io/benchmarks/motion_csv.h).
// Every true frame needs a prediction and every prediction a true frame; joint counts
// must agree.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct HorizonErrors {
  std::string horizon;
  int frames = 0;
  double joint_error = 0.0;        // J_e, metres
  double translation_error = 0.0;  // T_e, metres
  double rotation_error = 0.0;     // R_e, radians
};

struct EvalMotionSummary {
  int joints = 0;
  std::vector<HorizonErrors> horizons;  // by name
  // Means over the horizons (each horizon weighs the same).
  double joint_error = 0.0, translation_error = 0.0, rotation_error = 0.0;
};

// Errors (bad input) name the file and the (horizon, frame) that lacks its pair, or
// both files when the joint counts differ.
EvalMotionSummary EvaluateMotion(const std::filesystem::path& predicted,
                                 const std::filesystem::path& truth);

}  // namespace hoikit
