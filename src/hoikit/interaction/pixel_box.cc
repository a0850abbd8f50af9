#include "hoikit/interaction/pixel_box.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

double PixelBox::Diagonal() const { return std::hypot(Width(), Height()); }

PixelBox PixelBox::Expanded(double fraction) const {
  const double dx = fraction * Width(), dy = fraction * Height();
  return {x0 - dx, y0 - dy, x1 + dx, y1 + dy};
}

bool PixelBox::IsValid() const {
  return std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) &&
         std::isfinite(y1) && x1 >= x0 && y1 >= y0;
}

double IntersectionArea(const PixelBox& a, const PixelBox& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

double IntersectionOverUnion(const PixelBox& a, const PixelBox& b) {
  const double intersection = IntersectionArea(a, b);
  const double union_area = a.Area() + b.Area() - intersection;
  return union_area > 0.0 ? intersection / union_area : 0.0;
}

double CoveredFraction(const PixelBox& of, const PixelBox& by) {
  const double area = of.Area();
  return area > 0.0 ? IntersectionArea(of, by) / area : 0.0;
}

}  // namespace hoikit
