// Fingertip force readings per step: capture/forces.csv (docs/formats.md)
//
//   step,finger,force_n
//   0,thumb,4.012
//
// One row per step and finger: the reading of that fingertip's force sensor, newtons
// (seed 004 §4.3: one FSR per finger, range 10 N).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct ForceReading {
  int step = 0;        // rotation step, >= 0
  std::string finger;  // part name of markers/fingertips.csv
  double force_n = 0;  // sensor reading, newtons
};

// Writes atomically and exactly. A non-finite force, a negative step, a finger that is
// not a plain name or a repeated (step, finger) is Error(kInternal).
void WriteForcesCsv(const std::filesystem::path& path,
                    const std::vector<ForceReading>& readings);
// Reads in file order. Errors (kBadInput) name file, line and column: negative step,
// bad finger name, non-finite force, a (step, finger) given twice.
std::vector<ForceReading> ReadForcesCsv(const std::filesystem::path& path);

}  // namespace hoikit
