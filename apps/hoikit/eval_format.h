// Shared by the eval_*.cc files: number formatting for the text tables.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace hoikit::cli {

// "12.345" with `digits` decimals, or "-" when not finite.
inline std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

// One row of a two- or three-column table.
inline void PrintRow(const std::string& name, const std::string& a,
                     const std::string& b = "") {
  std::printf("  %-26s %12s %12s\n", name.c_str(), a.c_str(), b.c_str());
}

}  // namespace hoikit::cli
