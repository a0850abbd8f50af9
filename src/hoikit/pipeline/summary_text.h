// Pieces of the stage summaries' one-paragraph brief reports.
#pragma once

#include <string>

namespace hoikit {

// "0.250 px" when `low` and `high` print the same with `decimals` decimals, else
// "0.112 to 0.134 px".
std::string FormatRange(double low, double high, int decimals, const std::string& unit);

// A stage's cameras for its brief report: how many succeeded and the range of one
// figure over them (e.g. the reprojection RMS), and which failed and why.
struct CameraTally {
  int ok = 0;
  double low = 0.0, high = 0.0;  // the figure's range over the cameras that succeeded
  std::string failed;            // "name (reason), name (reason)"

  void AddOk(double figure);
  void AddFailed(const std::string& name, const std::string& reason);
  // FormatRange(low, high, 3, unit).
  std::string Range(const std::string& unit) const;
  // "; failed: name (reason), ..." or nothing.
  std::string FailedClause() const;
};

}  // namespace hoikit
