// Synthetic chessboard views for tests and benchmarks: a board projected through a
// known camera at random poses that keep every corner inside the image, plus Gaussian
// pixel noise. Deterministic for a given seed.
#pragma once

#include <cstdint>
#include <vector>

#include "hoikit/calib/intrinsics.h"
#include "hoikit/markers/chessboard.h"

namespace hoikit {

struct SyntheticViewsOptions {
  int num_views = 25;
  double noise_px = 0.2;  // standard deviation per pixel axis
  double min_depth_m = 0.35;
  double max_depth_m = 0.9;
  double max_tilt_deg = 50.0;  // tilt of the board normal away from the optical axis
  // Where the board centre may project: the central `spread` fraction of the image
  // (1 = anywhere; small values keep the board near the middle).
  double spread = 1.0;
  std::uint32_t seed = 1;

  // Throws hoikit::Error (kUsage): num_views >= 1, noise_px >= 0,
  // 0 < min_depth_m <= max_depth_m, 0 <= max_tilt_deg < 90, 0 < spread <= 1.
  void Check() const;
};

// Views named "view_000", ...; `cam_from_board` (optional) receives the true poses.
std::vector<BoardView> MakeSyntheticViews(const Camera& camera, const Chessboard& board,
                                          const SyntheticViewsOptions& options,
                                          std::vector<Rigid3d>* cam_from_board = nullptr);

}  // namespace hoikit
