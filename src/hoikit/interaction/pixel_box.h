// An axis-aligned box in an image (a detector's box), pixels in OpenCV's convention
// ((0, 0) the centre of the top-left pixel), with the overlap measures the proximity
// gate uses.
#pragma once

#include <Eigen/Core>

namespace hoikit {

struct PixelBox {
  double x0 = 0.0, y0 = 0.0;  // top-left corner, pixels
  double x1 = 0.0, y1 = 0.0;  // bottom-right corner, pixels (x1 >= x0, y1 >= y0)

  double Width() const { return x1 - x0; }
  double Height() const { return y1 - y0; }
  double Area() const { return Width() * Height(); }
  double Diagonal() const;
  Eigen::Vector2d Centre() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
  bool Contains(const Eigen::Vector2d& pixel) const {
    return pixel.x() >= x0 && pixel.x() <= x1 && pixel.y() >= y0 && pixel.y() <= y1;
  }
  // Every side moved outwards by `fraction` of the box's width (left, right) or
  // height (top, bottom); a negative fraction shrinks it about its centre.
  PixelBox Expanded(double fraction) const;
  // Finite corners in order (x1 >= x0, y1 >= y0).
  bool IsValid() const;
};

double IntersectionArea(const PixelBox& a, const PixelBox& b);
// Intersection over union, in [0, 1]; 0 when both are empty.
double IntersectionOverUnion(const PixelBox& a, const PixelBox& b);
// The share of `of` covered by `by`: intersection / area(of), in [0, 1].
double CoveredFraction(const PixelBox& of, const PixelBox& by);

}  // namespace hoikit
