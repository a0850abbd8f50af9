// Robust depth of a detector box and of single pixels in an aligned depth image
// (depth_image.h): the median of the valid pixels in the box's central part, with the
// holes (pixels without depth) counted, and a near / far quantile for the depth
// interval the proximity gate compares (proximity_gate.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "hoikit/interaction/depth_image.h"
#include "hoikit/interaction/pixel_box.h"
#include "hoikit/interaction/pixel_mask.h"

namespace hoikit {

struct BoxDepthOptions {
  // Only the box shrunk about its centre to this fraction of its width and height
  // counts: a detector's box holds background at its corners and edges.
  double inner_fraction = 0.7;
  // Fewer valid pixels: no depth for the box (a hole, a surface the sensor cannot see).
  int min_valid_pixels = 15;
  // The depth interval [near, far] of a box or of a set of samples: these quantiles.
  double near_quantile = 0.1;
  double far_quantile = 0.9;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct DepthSummary {
  int pixels = 0;  // pixels looked at
  int valid = 0;   // with depth
  int holes = 0;   // without (0 in the image)
  bool ok = false;  // valid >= min_valid_pixels (samples: >= 1)
  double median_m = 0.0;  // metres (ok only)
  double near_m = 0.0;    // the near quantile, metres
  double far_m = 0.0;     // the far quantile, metres
  bool excluded = false;  // the pixels of the exclusion mask were left out
};

// Which pixels of a box count for its depth: only those of `within` (when given), and
// not those of `mask` whose depth lies within [near_m, far_m] (metres) — every pixel of
// the mask when near_m > far_m (the default). For an object next to a hand: the
// object's pixels around the hand, without the hand's own, told from what is seen
// between and behind its fingers by their depth.
struct DepthSelection {
  const PixelMask* mask = nullptr;
  double near_m = 1.0;
  double far_m = 0.0;
  const PixelMask* within = nullptr;
};

// The depth of `box` (clipped to the image), of the pixels `select` keeps; when that
// leaves fewer than min_valid_pixels, the whole inner box counts (excluded = false)
// if `whole_box_fallback`, else the result is not ok. An empty
// image or a box outside it gives ok = false.
DepthSummary DepthOfBox(const DepthImage& depth, const PixelBox& box,
                        const BoxDepthOptions& options, const DepthSelection& select = {},
                        bool whole_box_fallback = true);

// The median of the valid depths in the (2 radius + 1)² window around `pixel`, metres;
// nullopt when the window is outside the image or holds no depth.
std::optional<double> DepthAtPixel(const DepthImage& depth, const Eigen::Vector2d& pixel,
                                   int radius = 1);

// Median and quantiles of depth samples (metres); ok when there is at least one.
DepthSummary SummariseDepths(std::vector<double> depths_m, int holes,
                             const BoxDepthOptions& options);

}  // namespace hoikit
