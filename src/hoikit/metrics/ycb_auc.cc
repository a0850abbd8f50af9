#include "hoikit/metrics/ycb_auc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hoikit {

double YcbVideoAuc(std::span<const double> distances, double max_distance) {
  const std::size_t n = distances.size();
  if (n == 0) return 0.0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> d(distances.begin(), distances.end());
  // MATLAB's sort puts NaN last, after +inf; both are dropped below, so mapping NaN
  // to +inf sorts identically.
  for (double& v : d) {
    if (std::isnan(v) || v > max_distance) v = kInf;
  }
  std::sort(d.begin(), d.end());
  // rec = [0; finite d; max], prec = [0; accuracy; accuracy(end)].
  std::vector<double> rec = {0.0}, prec = {0.0};
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(d[i])) continue;
    rec.push_back(d[i]);
    prec.push_back(static_cast<double>(i + 1) / static_cast<double>(n));
  }
  if (rec.size() == 1) return 0.0;
  rec.push_back(max_distance);
  prec.push_back(prec.back());
  for (std::size_t i = 1; i < prec.size(); ++i) prec[i] = std::max(prec[i], prec[i - 1]);
  double ap = 0.0;
  for (std::size_t i = 1; i < rec.size(); ++i) {
    if (rec[i] != rec[i - 1]) ap += (rec[i] - rec[i - 1]) * prec[i];
  }
  // The toolbox multiplies by 10 for its 0.1 m; keep that exact product.
  return max_distance == 0.1 ? ap * 10.0 : ap / max_distance;
}

double FractionBelow(std::span<const double> distances, double threshold) {
  if (distances.empty()) return 0.0;
  std::size_t c = 0;
  for (const double v : distances) {
    if (v < threshold) ++c;
  }
  return static_cast<double>(c) / static_cast<double>(distances.size());
}

}  // namespace hoikit
