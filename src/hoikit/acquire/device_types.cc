#include "hoikit/acquire/device_types.h"

namespace hoikit {

std::string FaultNames(unsigned faults) {
  static constexpr const char* kNames[] = {"stall", "driver fault", "FSR disconnected",
                                           "brown-out"};
  std::string names;
  for (int bit = 0; bit < 4; ++bit) {
    if ((faults & (1u << bit)) == 0) continue;
    if (!names.empty()) names += ", ";
    names += kNames[bit];
  }
  if (faults >> 4) names += names.empty() ? "unknown fault" : ", unknown fault";
  return names.empty() ? "none" : names;
}

}  // namespace hoikit
