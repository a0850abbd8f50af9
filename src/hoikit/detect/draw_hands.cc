#include "hoikit/detect/draw_hands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace hoikit {
namespace {

cv::Point2f ToCv(const Eigen::Vector2d& p) { return {float(p.x()), float(p.y())}; }

// Wrist white; thumb, index, middle, ring, pinky in distinct colours (BGR).
cv::Scalar FingerColour(int keypoint) {
  static const cv::Scalar kColours[] = {{255, 255, 255}, {0, 0, 255},   {0, 200, 255},
                                        {0, 220, 0},     {255, 160, 0}, {255, 0, 200}};
  return kColours[keypoint == 0 ? 0 : 1 + (keypoint - 1) / 4];
}

}  // namespace

void DrawHands(cv::Mat& bgr, const std::vector<HandDetection>& hands) {
  const double scale = std::max(1.0, std::max(bgr.cols, bgr.rows) / 640.0);
  const int thick = static_cast<int>(std::lround(2 * scale));
  for (const HandDetection& hand : hands) {
    for (int i = 1; i < kNumHandKeypoints; ++i) {
      cv::line(bgr, ToCv(hand.keypoints[kHandParent[i]].pixel),
               ToCv(hand.keypoints[i].pixel), FingerColour(i), thick, cv::LINE_AA);
    }
    for (int i = 0; i < kNumHandKeypoints; ++i) {
      cv::circle(bgr, ToCv(hand.keypoints[i].pixel),
                 static_cast<int>(std::lround(4 * scale)), FingerColour(i), cv::FILLED,
                 cv::LINE_AA);
      cv::circle(bgr, ToCv(hand.keypoints[i].pixel),
                 static_cast<int>(std::lround(4 * scale)), cv::Scalar(0, 0, 0), 1,
                 cv::LINE_AA);
    }
    char label[64];
    std::snprintf(label, sizeof(label), "%s %.2f",
                  hand.side == HandSide::kLeft ? "left" : "right", hand.score);
    cv::putText(bgr, label, ToCv(hand.keypoints[0].pixel) + cv::Point2f(8, 20),
                cv::FONT_HERSHEY_SIMPLEX, 0.6 * scale, cv::Scalar(0, 0, 0), thick + 2,
                cv::LINE_AA);
    cv::putText(bgr, label, ToCv(hand.keypoints[0].pixel) + cv::Point2f(8, 20),
                cv::FONT_HERSHEY_SIMPLEX, 0.6 * scale, cv::Scalar(255, 255, 255), thick,
                cv::LINE_AA);
  }
}

void DrawRegion(cv::Mat& bgr, const CropRegion& region) {
  const Eigen::Vector2d corners[4] = {
      ImageFromCrop(region, {0, 0}), ImageFromCrop(region, {1, 0}),
      ImageFromCrop(region, {1, 1}), ImageFromCrop(region, {0, 1})};
  for (int i = 0; i < 4; ++i) {
    cv::line(bgr, ToCv(corners[i]), ToCv(corners[(i + 1) % 4]), cv::Scalar(0, 255, 255),
             i == 0 ? 3 : 1, cv::LINE_AA);
  }
}

}  // namespace hoikit
