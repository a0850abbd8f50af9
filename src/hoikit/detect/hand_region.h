// Where the landmark model looks: the rotated square crop around a hand, from a palm
// detection (first frame, or a lost hand) or from the previous frame's landmarks
// (tracking). MediaPipe's palm_detection_detection_to_roi.pbtxt and
// hand_landmark_landmarks_to_roi.pbtxt, in pixels.
#pragma once

#include <Eigen/Core>
#include <array>

#include "hoikit/detect/crop_region.h"
#include "hoikit/detect/palm_decode.h"
#include "hoikit/hand/skeleton.h"

namespace hoikit {

// Rotation that turns the direction from `from` to `to` (pixels) into the crop's up
// (-y) direction: pi/2 - atan2(-(to.y - from.y), to.x - from.x), wrapped.
double UprightRotation(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

// MediaPipe's RectTransformationCalculator with square_long: shifts the centre by
// (shift_x * width, shift_y * height) along the crop's own axes, then makes the region
// a square of side scale * max(width, height).
CropRegion ExpandRegion(const CropRegion& region, double scale, double shift_x,
                        double shift_y);

// The hand crop from a palm (pixels): the palm box rotated so that wrist -> middle MCP
// points up, enlarged 2.6x and shifted by -0.5 of its height towards the fingers, so
// that the whole hand fits.
CropRegion HandRegionFromPalm(const PalmDetection& palm_in_image);

// The hand crop from landmarks (pixels): rotation from the wrist to the mean of the
// index, middle and ring MCPs (middle weighted 1/2), the landmarks' bounding box in
// that rotated frame, enlarged 2x and shifted by -0.1 of its height. MediaPipe uses
// the palm and lower-finger subset: wrist, thumb CMC/MCP/IP, and each finger's MCP and
// PIP; the fingertips are left out so that a bent finger does not shrink the crop.
CropRegion HandRegionFromLandmarks(
    const std::array<Eigen::Vector2d, kNumHandKeypoints>& landmarks_in_image);

}  // namespace hoikit
