#include "hoikit/io/tracking/step_finger_key.h"

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {

StepFinger StepFingerKeys::Read(const CsvTable& table, std::size_t row) {
  StepFinger key;
  key.step = table.Int(row, "step");
  if (key.step < 0) ThrowBadInput("steps are non-negative", table.Where(row, "step"));
  key.finger = table.String(row, "finger");
  if (!IsPlainName(key.finger)) {
    ThrowBadInput("'" + key.finger + "' is not a finger name", table.Where(row, "finger"),
                  "use the part names of markers/fingertips.csv");
  }
  keys_.Read(table, row, "step", key.step, key.finger);
  return key;
}

bool StepFingerKeys::Add(int step, const std::string& finger) {
  return step >= 0 && IsPlainName(finger) && keys_.Add(step, finger);
}

}  // namespace hoikit
