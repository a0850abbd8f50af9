// The pixels a detected hand covers, from its keypoints: capsules around the 20 bones
// of the skeleton and across the palm (index to pinky MCP), of radius
// radius_fraction × the palm length in pixels (wrist to middle MCP; a finger is about
// a quarter of the palm's length wide). Unlike the hand's box it leaves out what is
// seen between and around the fingers: an object behind the hand stays visible in
// its box's depth (gate_cues.h).
#pragma once

#include "hoikit/interaction/observations.h"
#include "hoikit/interaction/pixel_mask.h"

namespace hoikit {

// Only bones whose two keypoints score at least `min_score` are drawn. Without the
// wrist or middle MCP the palm length is taken as 0.45 × the box's diagonal.
PixelMask HandMaskOf(const HandObservation& hand, double min_score,
                     double radius_fraction = 0.25);

}  // namespace hoikit
