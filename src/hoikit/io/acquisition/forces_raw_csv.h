// The force sensors' raw ADC counts per rotation step: capture/forces_raw.csv
// (docs/acquisition.md). capture/forces.csv holds the same steps in newtons (through
// each sensor's calibration curve on the device, io/physics/forces_csv.h); this file
// keeps the counts they came from, so a session can be re-calibrated later.
//
//   step,rotation_rad,samples,thumb_raw,index_raw,middle_raw,pinky_raw
//   # FSR raw 12-bit ADC counts (0-4095) per rotation step, the mean of `samples`
//   # readings; newtons in forces.csv. rotation_rad: gripper rotation (box y axis).
//   0,0,5,2210.4,1320,1355.2,1301.8
//
// One column `<sensor>_raw` per sensor, in the device's order (its ID's SENSORS),
// counts as real numbers (means of integer readings).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct RawForceStep {
  int step = 0;                    // rotation step, >= 0
  double rotation_rad = 0.0;       // gripper rotation about the pronation axis
  int samples = 0;                 // readings averaged, >= 1
  std::vector<double> raw_counts;  // per sensor, mean ADC counts in [0, 4095]
};

struct RawForceReadings {
  std::vector<std::string> sensors;  // plain names; column `<sensor>_raw`
  std::vector<RawForceStep> steps;   // in file order
};

// Writes atomically. No sensor, a sensor that is not a plain name or is listed twice, a
// row whose count differs from the sensors', a negative or repeated step, fewer than
// one sample, a count outside [0, 4095] or a non-finite value is Error(kInternal).
void WriteRawForcesCsv(const std::filesystem::path& path, const RawForceReadings& readings);
// Reads in file order. Errors (kBadInput) name file, line and column: a missing
// `step`, `rotation_rad` or `samples` column, another column than `<sensor>_raw`, a
// negative or repeated step, a count outside [0, 4095], a value that is not a finite
// number.
RawForceReadings ReadRawForcesCsv(const std::filesystem::path& path);

}  // namespace hoikit
