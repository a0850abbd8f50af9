// The (step, finger) key that starts every row of the per-step, per-finger CSV tables
// (results/contacts.csv, ground_truth/contact_forces.csv): a non-negative step, a plain
// finger name (the part names of markers/fingertips.csv), and no key given twice.
#pragma once

#include <cstddef>
#include <string>

#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/csv_keys.h"

namespace hoikit {

struct StepFinger {
  int step = 0;
  std::string finger;
};

class StepFingerKeys {
 public:
  // Reads the "step" and "finger" columns of `row`. Throws Error(kBadInput) naming the
  // file, line and column for a negative step, a finger that is not a plain name, or a
  // key an earlier row already gave (naming that row's line).
  StepFinger Read(const CsvTable& table, std::size_t row);

  // For writers: false when the key is invalid or was already added.
  bool Add(int step, const std::string& finger);

 private:
  NumberNameKeys keys_;
};

}  // namespace hoikit
