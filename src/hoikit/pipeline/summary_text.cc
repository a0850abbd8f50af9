#include "hoikit/pipeline/summary_text.h"

#include <fmt/format.h>

#include <algorithm>

namespace hoikit {

std::string FormatRange(double low, double high, int decimals, const std::string& unit) {
  const std::string lo = fmt::format("{:.{}f}", low, decimals);
  const std::string hi = fmt::format("{:.{}f}", high, decimals);
  return lo == hi ? lo + " " + unit : lo + " to " + hi + " " + unit;
}

void CameraTally::AddOk(double figure) {
  low = ok == 0 ? figure : std::min(low, figure);
  high = ok == 0 ? figure : std::max(high, figure);
  ++ok;
}

void CameraTally::AddFailed(const std::string& name, const std::string& reason) {
  failed += fmt::format("{}{} ({})", failed.empty() ? "" : ", ", name, reason);
}

std::string CameraTally::Range(const std::string& unit) const {
  return FormatRange(low, high, 3, unit);
}

std::string CameraTally::FailedClause() const {
  return failed.empty() ? "" : "; failed: " + failed;
}

}  // namespace hoikit
