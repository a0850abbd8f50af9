// The depth a RealSense-like sensor sees of the handover scene (handover_scene.h),
// aligned to the colour camera: per pixel the z of the nearest surface along its ray
// (the table top, the back wall, the objects' boxes, the hand as capsules around its
// bones and a wider one along the palm), then the sensor's faults:
//
//   noise      σ_z = z² · 0.08 px / (940 px · 0.055 m): a D415's stereo depth error
//              (subpixel accuracy 0.08 at its 1280 × 720 depth focal length, 55 mm
//              baseline): 0.4 mm at 0.5 m, 4 mm at 1.6 m; rounded to millimetres;
//   edges      a pixel whose neighbour is more than 4 cm nearer or farther is a hole
//              with probability 0.4 (the invalidation band at depth discontinuities);
//   dropout    any pixel is a hole with probability 0.005.
//
// Also returns which surface each pixel sees (an object's index, the hand, or the
// background), from which the detectors' occlusions follow.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "hoikit/core/random.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/hand/skeleton.h"
#include "hoikit/interaction/depth_image.h"
#include "hoikit/sim/handover_scene.h"

namespace hoikit {

inline constexpr int kSurfaceBackground = -1;
inline constexpr int kSurfaceHand = 1000;

struct HandoverRender {
  std::vector<float> z_m;         // true depth per pixel (row-major), metres; 0 = none
  std::vector<std::int16_t> surface;  // kSurfaceBackground, an object index, kSurfaceHand
  DepthImage depth;               // what the sensor reports, millimetres
  std::vector<int> footprint_pixels;  // per object: pixels its box covers, unoccluded
  std::vector<int> visible_pixels;    // per object: pixels where it is the nearest
};

struct HandoverRenderOptions {
  double noise_subpixel = 0.08;  // stereo matching accuracy, disparity pixels
  double depth_focal_px = 940.0;
  double baseline_m = 0.055;
  double edge_jump_m = 0.04;
  double edge_hole_probability = 0.4;
  double dropout_probability = 0.005;
  double finger_radius_m = 0.009;
  double palm_radius_m = 0.015;  // a palm ~3 cm thick
};

// `objects_in_cam[i]` is the pose of scene.objects[i] at this instant.
HandoverRender RenderHandoverDepth(const HandoverScene& scene,
                                   const std::vector<Rigid3d>& objects_in_cam,
                                   const std::array<Eigen::Vector3d, kNumHandKeypoints>& hand,
                                   bool hand_present, const HandoverRenderOptions& options,
                                   Rng& rng);

}  // namespace hoikit
