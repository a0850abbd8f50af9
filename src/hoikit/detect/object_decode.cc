#include "hoikit/detect/object_decode.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hoikit {
namespace {

constexpr int kNumLayers = 6;
constexpr int kInputSize = 300;
constexpr double kMinScale = 0.2;
constexpr double kMaxScale = 0.95;
constexpr int kStrides[kNumLayers] = {16, 32, 64, 128, 256, 512};
constexpr double kAspectRatios[] = {1.0, 2.0, 0.5, 3.0, 0.3333};

double LayerScale(int layer) {
  return kMinScale + (kMaxScale - kMinScale) * layer / (kNumLayers - 1);
}

double Sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

std::vector<SsdAnchor> OidV4Anchors() {
  std::vector<SsdAnchor> anchors;
  for (int layer = 0; layer < kNumLayers; ++layer) {
    std::vector<std::pair<double, double>> shapes;  // (scale, aspect ratio)
    const double scale = LayerScale(layer);
    if (layer == 0) {
      shapes = {{0.1, 1.0}, {scale, 2.0}, {scale, 0.5}};
    } else {
      for (double ratio : kAspectRatios) shapes.emplace_back(scale, ratio);
      const double next = layer + 1 < kNumLayers ? LayerScale(layer + 1) : 1.0;
      shapes.emplace_back(std::sqrt(scale * next), 1.0);
    }
    const int cells = (kInputSize + kStrides[layer] - 1) / kStrides[layer];
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        for (const auto& [s, ratio] : shapes) {
          const double root = std::sqrt(ratio);
          anchors.push_back({(x + 0.5) / cells, (y + 0.5) / cells, s * root, s / root});
        }
      }
    }
  }
  return anchors;
}

std::vector<ObjectBox> DecodeObjectBoxes(const float* box_encodings,
                                         const float* class_logits,
                                         const std::vector<SsdAnchor>& anchors,
                                         int num_classes, double min_score) {
  std::vector<ObjectBox> boxes;
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    const float* logits = class_logits + i * num_classes;
    const int best =
        static_cast<int>(std::max_element(logits + 1, logits + num_classes) - logits);
    const double score = Sigmoid(logits[best]);
    if (score < min_score) continue;
    const float* e = box_encodings + 4 * i;
    const SsdAnchor& a = anchors[i];
    ObjectBox box;
    box.center = {e[1] / 10.0 * a.width + a.x, e[0] / 10.0 * a.height + a.y};
    box.size = {std::exp(e[3] / 5.0) * a.width, std::exp(e[2] / 5.0) * a.height};
    box.class_id = best;
    box.score = score;
    boxes.push_back(box);
  }
  return boxes;
}

double ObjectBoxIou(const ObjectBox& a, const ObjectBox& b) {
  const Eigen::Vector2d lo = (a.center - 0.5 * a.size).cwiseMax(b.center - 0.5 * b.size);
  const Eigen::Vector2d hi = (a.center + 0.5 * a.size).cwiseMin(b.center + 0.5 * b.size);
  const double inter = std::max(0.0, hi.x() - lo.x()) * std::max(0.0, hi.y() - lo.y());
  const double uni = a.size.prod() + b.size.prod() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

std::vector<ObjectBox> SuppressObjectBoxes(std::vector<ObjectBox> boxes,
                                           double iou_threshold, int max_boxes) {
  std::stable_sort(boxes.begin(), boxes.end(),
                   [](const ObjectBox& a, const ObjectBox& b) { return a.score > b.score; });
  std::vector<ObjectBox> kept;
  for (const ObjectBox& box : boxes) {
    if (static_cast<int>(kept.size()) >= max_boxes) break;
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const ObjectBox& k) {
      return k.class_id == box.class_id && ObjectBoxIou(k, box) > iou_threshold;
    });
    if (!overlaps) kept.push_back(box);
  }
  return kept;
}

ObjectBox ObjectBoxToImage(const ObjectBox& box, const CropRegion& region) {
  assert(region.rotation == 0.0);
  ObjectBox out = box;
  out.center = ImageFromCrop(region, box.center);
  out.size = box.size.cwiseProduct(Eigen::Vector2d(region.width, region.height));
  return out;
}

}  // namespace hoikit
