// Palm detector output decoding (MediaPipe palm_detection_cpu.pbtxt): SSD anchors,
// box and keypoint regression relative to the anchors, sigmoid scores, weighted
// non-maximum suppression.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hoikit/detect/crop_region.h"

namespace hoikit {

// Palm keypoints of the detector, in its output order.
enum PalmKeypoint : int {
  kPalmWrist = 0,  // centre of the wrist
  kPalmIndexMcp = 1,
  kPalmMiddleMcp = 2,  // with kPalmWrist, sets the hand's rotation
  kPalmRingMcp = 3,
  kPalmPinkyMcp = 4,
  kPalmThumbCmc = 5,
  kPalmThumbMcp = 6,
};
inline constexpr int kNumPalmKeypoints = 7;

// One palm: a box and 7 keypoints, in normalised crop coordinates of the region the
// detector saw (DecodePalms) or in image pixels (after PalmToImage).
struct PalmDetection {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();              // box width, height
  std::array<Eigen::Vector2d, kNumPalmKeypoints> keypoints{};  // not zeroed by default
  double score = 0.0;                                          // probability in [0, 1]
};

// An SSD anchor centre in normalised input coordinates (the palm model uses fixed
// anchor sizes of 1, so only centres matter).
struct Anchor {
  double x = 0.0;
  double y = 0.0;
};

// The 2016 anchors of the 192x192 palm model: MediaPipe's SsdAnchorsCalculator with
// 4 layers, strides 8, 16, 16, 16, aspect ratio 1 plus the interpolated one, offset
// 0.5 - i.e. 24x24 cells x 2 anchors then 12x12 cells x 6 anchors, cells row-major.
std::vector<Anchor> PalmAnchors();

// Decodes raw outputs: `regressors` [anchors x 18] (x, y, w, h, then 7 keypoint x, y,
// in input pixels relative to the anchor), `scores` [anchors] (logits, clipped to
// +-100 before the sigmoid). Keeps detections with score >= min_score.
std::vector<PalmDetection> DecodePalms(const float* regressors, const float* scores,
                                       const std::vector<Anchor>& anchors, int input_size,
                                       double min_score);

// MediaPipe's weighted NMS: in order of score, each detection absorbs every remaining
// one whose box IoU with it exceeds `iou_threshold`; the result has the score-weighted
// mean box and keypoints of the group and the group's best score.
std::vector<PalmDetection> WeightedNms(std::vector<PalmDetection> detections,
                                       double iou_threshold);

// Maps a detection from normalised coordinates of `region` (rotation 0) to pixels.
PalmDetection PalmToImage(const PalmDetection& palm, const CropRegion& region);

}  // namespace hoikit
