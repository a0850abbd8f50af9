// Drawings of detected hands for a person to check: bones of the 21-point skeleton,
// joints coloured by finger, the side and score, optionally the landmark crop.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "hoikit/detect/crop_region.h"
#include "hoikit/hand/keypoints.h"

namespace hoikit {

// Draws `hands` onto `bgr` (8-bit BGR) in place.
void DrawHands(cv::Mat& bgr, const std::vector<HandDetection>& hands);

// Draws the outline of a crop region, its top edge thicker (the fingers' side).
void DrawRegion(cv::Mat& bgr, const CropRegion& region);

}  // namespace hoikit
