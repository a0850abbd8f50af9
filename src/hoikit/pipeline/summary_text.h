// Pieces of the stage summaries' one-paragraph brief reports.
#pragma once

#include <string>

namespace hoikit {

// "0.250 px" when `low` and `high` print the same with `decimals` decimals, else
// "0.112 to 0.134 px".
std::string FormatRange(double low, double high, int decimals, const std::string& unit);

}  // namespace hoikit
