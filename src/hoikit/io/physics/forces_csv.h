// Fingertip force readings per rotation step: capture/forces.csv (docs/formats.md)
//
//   step,rotation_rad,thumb_n,index_n,middle_n,pinky_n
//   # Fingertip force sensor readings per rotation step (FSR, newtons, range 0-10 N).
//   # rotation_rad: gripper rotation about its pronation axis (box y axis).
//   0,0,4.0123,1.377,1.402,1.251
//   1,0.3141592653589793,4.0087,1.398,1.381,1.262
//
// One row per rotation step, as the acquisition routine records them (seed 004 §5.1:
// the gripper rotates to the step's angle, then the firmware reads every fingertip
// sensor together; §4.3: one FSR per finger, range 10 N): the step, the gripper's
// rotation about its pronation axis at that step (radians), and one column
// `<finger>_n` per fingertip, that sensor's reading in newtons. The fingers are the
// part names of markers/fingertips.csv (session.yaml's `fingertips`), in column order.
// The two comment lines are written and ignored on reading.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct ForceStep {
  int step = 0;                 // rotation step, >= 0
  double rotation_rad = 0.0;    // gripper rotation about the pronation axis
  std::vector<double> force_n;  // per finger of ForceReadings::fingers, newtons
};

struct ForceReadings {
  std::vector<std::string> fingers;  // plain names; column `<finger>_n`
  std::vector<ForceStep> steps;      // in file order

  // The reading of `finger` at row `row`; asserts the finger is listed.
  double Force(std::size_t row, const std::string& finger) const;
};

// Writes atomically and exactly. No finger, a finger that is not a plain name or is
// listed twice, a row whose force count differs from the fingers', a negative or
// repeated step, or a non-finite value is Error(kInternal).
void WriteForcesCsv(const std::filesystem::path& path, const ForceReadings& readings);
// Reads in file order. Errors (kBadInput) name file, line and column: a missing
// `step` or `rotation_rad` column, no `<finger>_n` column, another column, a negative
// or repeated step, a value that is not a finite number.
ForceReadings ReadForcesCsv(const std::filesystem::path& path);

}  // namespace hoikit
