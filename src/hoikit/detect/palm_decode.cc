#include "hoikit/detect/palm_decode.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hoikit {
namespace {

// Box corners (min, max) of a detection.
double DetectionIou(const PalmDetection& a, const PalmDetection& b) {
  const Eigen::Vector2d a0 = a.center - 0.5 * a.size, a1 = a.center + 0.5 * a.size;
  const Eigen::Vector2d b0 = b.center - 0.5 * b.size, b1 = b.center + 0.5 * b.size;
  const Eigen::Vector2d lo = a0.cwiseMax(b0), hi = a1.cwiseMin(b1);
  const double inter = std::max(0.0, hi.x() - lo.x()) * std::max(0.0, hi.y() - lo.y());
  const double uni = a.size.prod() + b.size.prod() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

}  // namespace

std::vector<Anchor> PalmAnchors() {
  constexpr int kInput = 192;
  constexpr int kStrides[] = {8, 16, 16, 16};
  constexpr int kNumLayers = 4;
  std::vector<Anchor> anchors;
  for (int layer = 0; layer < kNumLayers;) {
    // Consecutive layers with the same stride share one feature map; each layer puts
    // two anchors (aspect ratio 1 and the interpolated scale) on every cell.
    int last = layer;
    while (last + 1 < kNumLayers && kStrides[last + 1] == kStrides[layer]) ++last;
    const int per_cell = 2 * (last - layer + 1);
    const int cells = (kInput + kStrides[layer] - 1) / kStrides[layer];
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        for (int k = 0; k < per_cell; ++k) {
          anchors.push_back({(x + 0.5) / cells, (y + 0.5) / cells});
        }
      }
    }
    layer = last + 1;
  }
  return anchors;
}

std::vector<PalmDetection> DecodePalms(const float* regressors, const float* scores,
                                       const std::vector<Anchor>& anchors, int input_size,
                                       double min_score) {
  constexpr int kCoords = 4 + 2 * kNumPalmKeypoints;
  std::vector<PalmDetection> out;
  const double scale = 1.0 / input_size;
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    const double logit = std::clamp(static_cast<double>(scores[i]), -100.0, 100.0);
    const double score = 1.0 / (1.0 + std::exp(-logit));
    if (score < min_score) continue;
    const float* r = regressors + i * kCoords;
    const Eigen::Vector2d anchor(anchors[i].x, anchors[i].y);
    PalmDetection d;
    d.score = score;
    d.center = anchor + scale * Eigen::Vector2d(r[0], r[1]);
    d.size = scale * Eigen::Vector2d(r[2], r[3]);
    for (int k = 0; k < kNumPalmKeypoints; ++k) {
      d.keypoints[k] = anchor + scale * Eigen::Vector2d(r[4 + 2 * k], r[5 + 2 * k]);
    }
    if (!(d.size.x() > 0.0 && d.size.y() > 0.0)) continue;
    out.push_back(d);
  }
  return out;
}

std::vector<PalmDetection> WeightedNms(std::vector<PalmDetection> detections,
                                       double iou_threshold) {
  std::stable_sort(
      detections.begin(), detections.end(),
      [](const PalmDetection& a, const PalmDetection& b) { return a.score > b.score; });
  std::vector<PalmDetection> kept;
  std::vector<bool> used(detections.size(), false);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (used[i]) continue;
    const PalmDetection& best = detections[i];
    PalmDetection sum;
    sum.score = best.score;
    for (auto& k : sum.keypoints) k.setZero();
    double weight = 0.0;
    for (std::size_t j = i; j < detections.size(); ++j) {
      if (used[j] || (j != i && DetectionIou(best, detections[j]) <= iou_threshold))
        continue;
      used[j] = true;
      const double w = detections[j].score;
      weight += w;
      sum.center += w * detections[j].center;
      sum.size += w * detections[j].size;
      for (int k = 0; k < kNumPalmKeypoints; ++k)
        sum.keypoints[k] += w * detections[j].keypoints[k];
    }
    sum.center /= weight;
    sum.size /= weight;
    for (auto& k : sum.keypoints) k /= weight;
    kept.push_back(sum);
  }
  return kept;
}

PalmDetection PalmToImage(const PalmDetection& palm, const CropRegion& region) {
  assert(region.rotation == 0.0);
  PalmDetection out = palm;
  out.center = ImageFromCrop(region, palm.center);
  out.size = palm.size.cwiseProduct(Eigen::Vector2d(region.width, region.height));
  for (int k = 0; k < kNumPalmKeypoints; ++k)
    out.keypoints[k] = ImageFromCrop(region, palm.keypoints[k]);
  return out;
}

}  // namespace hoikit
