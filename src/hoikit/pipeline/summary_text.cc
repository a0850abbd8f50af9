#include "hoikit/pipeline/summary_text.h"

#include <fmt/format.h>

namespace hoikit {

std::string FormatRange(double low, double high, int decimals, const std::string& unit) {
  const std::string lo = fmt::format("{:.{}f}", low, decimals);
  const std::string hi = fmt::format("{:.{}f}", high, decimals);
  return lo == hi ? lo + " " + unit : lo + " to " + hi + " " + unit;
}

}  // namespace hoikit
