#include "hoikit/core/random.h"

#include <vector>

namespace hoikit {
namespace {

// Inverse of the standard normal CDF by bisection on erfc (run once, 2^16 values).
double NormalQuantile(double p) {
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::numbers::sqrt2) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const std::vector<float>& QuantileTable() {
  static const std::vector<float> table = [] {
    constexpr int kSize = 1 << 16;
    std::vector<float> t(kSize);
    for (int i = 0; i < kSize / 2; ++i) {
      const float q = static_cast<float>(NormalQuantile((i + 0.5) / kSize));
      t[i] = q;
      t[kSize - 1 - i] = -q;  // exactly symmetric: zero mean
    }
    return t;
  }();
  return table;
}

}  // namespace

double FastNormal(std::uint64_t bits) { return QuantileTable()[bits >> 48]; }

}  // namespace hoikit
