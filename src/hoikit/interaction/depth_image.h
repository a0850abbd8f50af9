// A depth image aligned to the colour image (the RealSense convention: the depth
// stream registered to the colour camera, one depth per colour pixel), in
// millimetres, 0 where the sensor has no depth (a hole). In memory only; the 16-bit
// PNG files are read and written by io/handover/depth_png.h.
#pragma once

#include <cstdint>
#include <vector>

namespace hoikit {

struct DepthImage {
  int width = 0;   // pixels, = the colour camera's
  int height = 0;  // pixels
  std::vector<std::uint16_t> millimetres;  // row-major, width × height; 0 = no depth

  DepthImage() = default;
  DepthImage(int width, int height)
      : width(width),
        height(height),
        millimetres(static_cast<std::size_t>(width) * height, 0) {}

  bool empty() const { return millimetres.empty(); }
  std::uint16_t at(int x, int y) const {
    return millimetres[static_cast<std::size_t>(y) * width + x];
  }
  std::uint16_t& at(int x, int y) {
    return millimetres[static_cast<std::size_t>(y) * width + x];
  }
};

}  // namespace hoikit
