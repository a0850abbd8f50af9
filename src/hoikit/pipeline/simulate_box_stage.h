// Writes a complete synthetic acquisition-box session (the layout of io/session.h):
// session.yaml, marker maps, calibration and capture images, fingertip forces, and
// the ground truth (intrinsics, rig, object and fingertip poses, mass properties,
// contact forces, board poses, the true pixel position of every visible corner).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "hoikit/sim/box_world.h"
#include "hoikit/sim/calib_views.h"
#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/render.h"

namespace hoikit {

struct BoxSessionOptions {
  BoxWorldOptions world;
  CalibViewsOptions calib;
  RenderOptions render;
  LightFalloffOptions light;
  std::string source;  // recorded in session.yaml, e.g. the command line
  // PNG zlib level 0-9 (Huffman-only strategy, where the level matters little).
  int png_compression = 1;
  // Called once per image written, possibly from several threads; may be empty.
  std::function<void()> on_image;

  void Check() const;
};

struct BoxSessionSummary {
  int cameras = 0;
  int steps = 0;
  int calib_views = 0;  // per camera
  int images = 0;
  std::size_t marker_corners = 0;  // visible marker corners over all capture images
  std::size_t board_corners = 0;   // board corners over all calibration views
  std::size_t pixels_supersampled = 0;
  std::size_t bytes_written = 0;    // images only
  double min_normal_force_n = 0.0;  // smallest true fingertip force over all steps
  // Wall time per stage, seconds.
  double seconds_world = 0.0;    // world, poses, forces, small files
  double seconds_rays = 0.0;     // per-camera ray precomputation
  double seconds_calib = 0.0;    // render + write calibration views
  double seconds_capture = 0.0;  // render + write capture images
  double seconds_total = 0.0;
};

// Writes the session under `root` (created if missing; existing files with the same
// names are replaced). Throws Error(kIo) naming the path when it cannot be written.
BoxSessionSummary WriteBoxSession(const std::filesystem::path& root,
                                  const BoxSessionOptions& options);

}  // namespace hoikit
