// A set of pixels within a rectangle of the image (a bitmap over it), for leaving
// pixels out of a box's depth (box_depth.h): the pixels a hand covers
// (hand_mask.h), or a whole box.
#pragma once

#include <cstdint>
#include <vector>

#include "hoikit/interaction/pixel_box.h"

namespace hoikit {

class PixelMask {
 public:
  PixelMask() = default;
  // An empty mask over the integer pixels [x0, x0 + width) × [y0, y0 + height).
  PixelMask(int x0, int y0, int width, int height);
  // Every pixel centre inside `box`.
  static PixelMask FromBox(const PixelBox& box);

  bool Contains(int x, int y) const {
    const int u = x - x0_, v = y - y0_;
    return u >= 0 && v >= 0 && u < width_ && v < height_ &&
           bits_[static_cast<std::size_t>(v) * width_ + u] != 0;
  }
  void Set(int x, int y) {
    const int u = x - x0_, v = y - y0_;
    if (u >= 0 && v >= 0 && u < width_ && v < height_) {
      bits_[static_cast<std::size_t>(v) * width_ + u] = 1;
    }
  }
  int Count() const;

 private:
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::vector<std::uint8_t> bits_;
};

}  // namespace hoikit
