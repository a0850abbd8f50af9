#include "hoikit/interaction/pixel_mask.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

PixelMask::PixelMask(int x0, int y0, int width, int height)
    : x0_(x0),
      y0_(y0),
      width_(std::max(0, width)),
      height_(std::max(0, height)),
      bits_(static_cast<std::size_t>(width_) * height_, 0) {}

PixelMask PixelMask::FromBox(const PixelBox& box) {
  if (!box.IsValid()) return {};
  const int x0 = static_cast<int>(std::ceil(box.x0)), y0 = static_cast<int>(std::ceil(box.y0));
  const int x1 = static_cast<int>(std::floor(box.x1)), y1 = static_cast<int>(std::floor(box.y1));
  PixelMask mask(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  std::fill(mask.bits_.begin(), mask.bits_.end(), 1);
  return mask;
}

int PixelMask::Count() const {
  return static_cast<int>(std::count(bits_.begin(), bits_.end(), 1));
}

}  // namespace hoikit
