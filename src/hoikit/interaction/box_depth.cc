#include "hoikit/interaction/box_depth.h"

#include <algorithm>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/median.h"

namespace hoikit {

void BoxDepthOptions::Check() const {
  HOIKIT_CHECK_OPTION(BoxDepthOptions, inner_fraction,
                      inner_fraction > 0.0 && inner_fraction <= 1.0);
  HOIKIT_CHECK_OPTION(BoxDepthOptions, min_valid_pixels, min_valid_pixels >= 1);
  HOIKIT_CHECK_OPTION(BoxDepthOptions, near_quantile,
                      near_quantile >= 0.0 && near_quantile <= 0.5);
  HOIKIT_CHECK_OPTION(BoxDepthOptions, far_quantile,
                      far_quantile >= 0.5 && far_quantile <= 1.0);
}

namespace {

double Quantile(std::vector<double>& sorted_in_place, double q) {
  const std::size_t k = static_cast<std::size_t>(
      std::lround(q * static_cast<double>(sorted_in_place.size() - 1)));
  std::nth_element(sorted_in_place.begin(), sorted_in_place.begin() + k,
                   sorted_in_place.end());
  return sorted_in_place[k];
}

// Integer pixel range [lo, hi] covered by [a, b] (pixel centres), clipped to [0, n).
void PixelRange(double a, double b, int n, int* lo, int* hi) {
  *lo = std::max(0, static_cast<int>(std::ceil(a - 0.5)));
  *hi = std::min(n - 1, static_cast<int>(std::floor(b + 0.5)));
}

}  // namespace

DepthSummary SummariseDepths(std::vector<double> depths_m, int holes,
                             const BoxDepthOptions& options) {
  DepthSummary s;
  s.valid = static_cast<int>(depths_m.size());
  s.holes = holes;
  s.pixels = s.valid + holes;
  if (depths_m.empty()) return s;
  s.ok = true;
  s.near_m = Quantile(depths_m, options.near_quantile);
  s.far_m = Quantile(depths_m, options.far_quantile);
  s.median_m = Median(std::move(depths_m));
  return s;
}

DepthSummary DepthOfBox(const DepthImage& depth, const PixelBox& box,
                        const BoxDepthOptions& options, const DepthSelection& select,
                        bool whole_box_fallback) {
  DepthSummary none;
  if (depth.empty() || !box.IsValid()) return none;
  const PixelBox inner = box.Expanded(-0.5 * (1.0 - options.inner_fraction));
  int x_lo, x_hi, y_lo, y_hi;
  PixelRange(inner.x0, inner.x1, depth.width, &x_lo, &x_hi);
  PixelRange(inner.y0, inner.y1, depth.height, &y_lo, &y_hi);
  if (x_lo > x_hi || y_lo > y_hi) return none;
  for (const bool use_exclusion : {true, false}) {
    if (use_exclusion && select.mask == nullptr && select.within == nullptr) continue;
    const bool by_depth = select.near_m <= select.far_m;
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(x_hi - x_lo + 1) * (y_hi - y_lo + 1));
    int holes = 0;
    for (int y = y_lo; y <= y_hi; ++y) {
      for (int x = x_lo; x <= x_hi; ++x) {
        const std::uint16_t mm = depth.at(x, y);
        if (use_exclusion) {
          if (select.within != nullptr && !select.within->Contains(x, y)) continue;
          if (select.mask != nullptr && select.mask->Contains(x, y)) {
            const double z = 1e-3 * mm;
            if (!by_depth || mm == 0 || (z >= select.near_m && z <= select.far_m)) continue;
          }
        }
        if (mm == 0) {
          ++holes;
        } else {
          values.push_back(1e-3 * mm);
        }
      }
    }
    if (use_exclusion && whole_box_fallback &&
        static_cast<int>(values.size()) < options.min_valid_pixels) {
      continue;  // too little of the box outside `exclude`: use all of it
    }
    DepthSummary s = SummariseDepths(std::move(values), holes, options);
    s.ok = s.valid >= options.min_valid_pixels;
    s.excluded = use_exclusion;
    return s;
  }
  return none;
}

std::optional<double> DepthAtPixel(const DepthImage& depth, const Eigen::Vector2d& pixel,
                                   int radius) {
  if (depth.empty() || !pixel.allFinite()) return std::nullopt;
  const int cx = static_cast<int>(std::lround(pixel.x()));
  const int cy = static_cast<int>(std::lround(pixel.y()));
  double values[121];
  int n = 0;
  const int r = std::clamp(radius, 0, 5);
  for (int y = cy - r; y <= cy + r; ++y) {
    if (y < 0 || y >= depth.height) continue;
    for (int x = cx - r; x <= cx + r; ++x) {
      if (x < 0 || x >= depth.width) continue;
      const std::uint16_t mm = depth.at(x, y);
      if (mm != 0) values[n++] = 1e-3 * mm;
    }
  }
  if (n == 0) return std::nullopt;
  std::nth_element(values, values + n / 2, values + n);
  return values[n / 2];
}

}  // namespace hoikit
