// The ranging calibration JSON (hoikit range calibrate's output).
#include "fuzz_harness.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"

namespace hoikit::fuzz {

int FuzzRanging(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return Refusable([&] { ParseRangingCalibration(text, "fuzz.json"); });
}

}  // namespace hoikit::fuzz
