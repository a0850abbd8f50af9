// Decoding of Objectron's SSD MobileNetV2 object detector (MediaPipe
// object_detection_oid_v4_cpu.pbtxt): the 1917 SSD anchors, box regression relative to
// the anchors, sigmoid class scores, per-class non-maximum suppression.
//
// Boxes are in normalised input coordinates: (0,0) the input's top-left corner, (1,1)
// its bottom-right; the detector sees the whole image stretched to 300x300, so these
// are also normalised image coordinates (ObjectBoxToImage turns them into pixels).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/detect/crop_region.h"

namespace hoikit {

// An SSD anchor: centre and size in normalised input coordinates.
struct SsdAnchor {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
};

// One object: its axis-aligned box, its best class (index into the detector's label
// map; 0 is the background "???" and never reported) and that class's probability.
struct ObjectBox {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // width, height
  int class_id = 0;
  double score = 0.0;  // probability in [0, 1]
};

// The 1917 anchors of the 300x300 detector: MediaPipe's SsdAnchorsCalculator (the
// TensorFlow Object Detection API's multiple-grid generator) with 6 layers, strides
// 16, 32, 64, 128, 256, 512 (feature maps of ceil(300 / stride) = 19, 10, 5, 3, 2, 1
// cells), scales 0.2 to 0.95 linearly, aspect ratios 1, 2, 1/2, 3, 1/3 plus the
// interpolated scale sqrt(s_i s_{i+1}) at ratio 1; the lowest layer reduced to
// (0.1, 1), (0.2, 2), (0.2, 1/2). Cells row-major, anchors of a cell consecutive.
std::vector<SsdAnchor> OidV4Anchors();

// Decodes raw outputs: `box_encodings` [anchors x 4] = (ty, tx, th, tw) with
// y = ty / 10 * anchor.h + anchor.y, x = tx / 10 * anchor.w + anchor.x,
// h = exp(th / 5) * anchor.h, w = exp(tw / 5) * anchor.w; `class_logits`
// [anchors x num_classes]. Each anchor's best non-background class is kept when its
// sigmoid is at least min_score.
std::vector<ObjectBox> DecodeObjectBoxes(const float* box_encodings,
                                         const float* class_logits,
                                         const std::vector<SsdAnchor>& anchors,
                                         int num_classes, double min_score);

// Intersection over union of two boxes (0 when both are empty).
double ObjectBoxIou(const ObjectBox& a, const ObjectBox& b);

// Hard NMS per class: in order of score, a box is kept unless a kept box of the same
// class overlaps it with IoU above iou_threshold; at most max_boxes, best first.
std::vector<ObjectBox> SuppressObjectBoxes(std::vector<ObjectBox> boxes,
                                           double iou_threshold, int max_boxes);

// Maps a box from normalised coordinates of `region` (rotation 0) to pixels.
ObjectBox ObjectBoxToImage(const ObjectBox& box, const CropRegion& region);

}  // namespace hoikit
