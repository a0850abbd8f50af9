// The synthetic renderer: ray casting through the exact camera model, per-pixel
// occlusion among the scene's quads, adaptive supersampling at edges, optical blur,
// camera light fall-off and sensor noise. Deterministic: the output depends only on
// the inputs and `image_seed`, never on thread scheduling.
//
// Cost per image: one ray-plane test per pixel and covering quad (quads are culled to
// their projected bounding box, back faces and quads behind the camera are skipped),
// then supersamples only where a pixel differs from a neighbour.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/scene.h"

namespace hoikit {

struct RenderOptions {
  // Sub-samples per axis on pixels next to an edge (4 -> 16 samples): with a box
  // filter this resolves edge positions to ~1/30 px, below the blur and noise.
  int supersamples = 4;
  // A pixel is supersampled when its value differs from one of its 8 neighbours by
  // more than this (radiance units, white paper ~0.9); texture edges are > 0.3, so
  // only smooth shading gradients stay below it.
  float edge_threshold = 0.01f;
  // Gaussian optical blur (lens and demosaicing), standard deviation in pixels.
  double blur_sigma_px = 0.7;
  // Additive Gaussian sensor noise, standard deviation in 8-bit grey levels.
  double noise_sigma = 2.0;
  // Grey level of radiance 1 at full gain.
  double exposure = 235.0;

  void Check() const;
};

// Statistics of one render, for benchmarks and timing reports.
struct RenderStats {
  std::size_t quads_drawn = 0;  // quads that survived culling
  std::size_t pixels_supersampled = 0;
};

// Renders `scene` (world frame) seen by a camera at `cam_from_world`, as an 8-bit grey
// image of the camera's size.
cv::Mat RenderImage(const Scene& scene, const CameraRays& rays,
                    const Rigid3d& cam_from_world, const RenderOptions& options,
                    std::uint64_t image_seed, RenderStats* stats = nullptr);

}  // namespace hoikit
