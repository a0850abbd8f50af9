#include "hoikit/interaction/hand_mask.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace hoikit {
namespace {

void DrawCapsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius,
                 PixelMask* mask) {
  const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()) - radius));
  const int x1 = static_cast<int>(std::ceil(std::max(a.x(), b.x()) + radius));
  const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()) - radius));
  const int y1 = static_cast<int>(std::ceil(std::max(a.y(), b.y()) + radius));
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double r2 = radius * radius;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d p(x, y);
      const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
      if ((p - (a + s * ab)).squaredNorm() <= r2) mask->Set(x, y);
    }
  }
}

}  // namespace

PixelMask HandMaskOf(const HandObservation& hand, double min_score,
                     double radius_fraction) {
  const auto& k = hand.keypoints;
  const bool palm_known = k[kWrist].score >= min_score && k[kMiddleMcp].score >= min_score;
  const double palm_px = palm_known ? (k[kWrist].pixel - k[kMiddleMcp].pixel).norm()
                                    : 0.45 * hand.box.Diagonal();
  const double radius = std::max(1.0, radius_fraction * palm_px);
  std::vector<std::pair<int, int>> bones;
  for (int i = 1; i < kNumHandKeypoints; ++i) bones.emplace_back(kHandParent[i], i);
  bones.emplace_back(kIndexMcp, kMiddleMcp);
  bones.emplace_back(kMiddleMcp, kRingMcp);
  bones.emplace_back(kRingMcp, kPinkyMcp);
  bones.emplace_back(kThumbCmc, kIndexMcp);
  double x0 = hand.box.x0, y0 = hand.box.y0, x1 = hand.box.x1, y1 = hand.box.y1;
  for (const Keypoint2D& p : k) {
    if (p.score < min_score || !p.pixel.allFinite()) continue;
    x0 = std::min(x0, p.pixel.x());
    y0 = std::min(y0, p.pixel.y());
    x1 = std::max(x1, p.pixel.x());
    y1 = std::max(y1, p.pixel.y());
  }
  if (!std::isfinite(x0 + y0 + x1 + y1)) return {};
  PixelMask mask(static_cast<int>(std::floor(x0 - radius)), static_cast<int>(std::floor(y0 - radius)),
                 static_cast<int>(std::ceil(x1 - x0 + 2 * radius)) + 2,
                 static_cast<int>(std::ceil(y1 - y0 + 2 * radius)) + 2);
  for (const auto& [a, b] : bones) {
    if (k[a].score < min_score || k[b].score < min_score) continue;
    if (!k[a].pixel.allFinite() || !k[b].pixel.allFinite()) continue;
    DrawCapsule(k[a].pixel, k[b].pixel, radius, &mask);
  }
  return mask;
}

}  // namespace hoikit
