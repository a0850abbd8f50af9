#include "hoikit/calib/synthetic_views.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "hoikit/core/check.h"

namespace hoikit {

void SyntheticViewsOptions::Check() const {
  HOIKIT_CHECK_OPTION(SyntheticViewsOptions, num_views, num_views >= 1);
  HOIKIT_CHECK_OPTION(SyntheticViewsOptions, noise_px, noise_px >= 0.0);
  HOIKIT_CHECK_OPTION(SyntheticViewsOptions, min_depth_m, min_depth_m > 0.0);
  HOIKIT_CHECK_OPTION(SyntheticViewsOptions, max_depth_m, max_depth_m >= min_depth_m);
  HOIKIT_CHECK_OPTION(SyntheticViewsOptions, max_tilt_deg,
                      max_tilt_deg >= 0.0 && max_tilt_deg < 90.0);
  HOIKIT_CHECK_OPTION(SyntheticViewsOptions, spread, spread > 0.0 && spread <= 1.0);
}

std::vector<BoardView> MakeSyntheticViews(const Camera& camera, const Chessboard& board,
                                          const SyntheticViewsOptions& options,
                                          std::vector<Rigid3d>* cam_from_board) {
  options.Check();
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, options.noise_px);
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < board.NumCorners(); ++i) corners.push_back(board.CornerInBoard(i));
  const Eigen::Vector3d centre((board.cols - 1) * board.square_m / 2,
                               (board.rows - 1) * board.square_m / 2, 0.0);
  std::vector<BoardView> views;
  if (cam_from_board) cam_from_board->clear();
  for (int attempt = 0;
       attempt < 100000 && static_cast<int>(views.size()) < options.num_views;
       ++attempt) {
    // Boards near the border fit less often, so aim there more: a coordinate
    // s in [-1, 1] is pushed outwards by sqrt(|s|).
    auto outward = [&] {
      const double s = 2.0 * u01(rng) - 1.0;
      return 0.5 + 0.5 * options.spread * std::copysign(std::sqrt(std::abs(s)), s);
    };
    const Eigen::Vector2d target(outward() * camera.width, outward() * camera.height);
    const auto ray = camera.CamFromImg(target);
    if (!ray) continue;
    const double depth =
        options.min_depth_m + (options.max_depth_m - options.min_depth_m) * u01(rng);
    const double tilt = options.max_tilt_deg * M_PI / 180.0 * std::sqrt(u01(rng));
    const double tilt_axis = 2 * M_PI * u01(rng);
    const double spin = 2 * M_PI * u01(rng);
    const Eigen::Matrix3d rotation =
        (Eigen::AngleAxisd(tilt,
                           Eigen::Vector3d(std::cos(tilt_axis), std::sin(tilt_axis), 0)) *
         Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const Eigen::Vector3d centre_in_cam =
        depth * Eigen::Vector3d(ray->x(), ray->y(), 1.0);
    const Rigid3d pose(rotation, centre_in_cam - rotation * centre);
    BoardView view;
    bool ok = true;
    for (const Eigen::Vector3d& x : corners) {
      const Eigen::Vector3d x_in_cam = pose * x;
      if (x_in_cam.z() <= 0.05) {
        ok = false;
        break;
      }
      const Eigen::Vector2d pixel = camera.ImgFromCam(x_in_cam);
      // Keep to the image and to where the model is one-to-one.
      const auto back = camera.CamFromImg(pixel);
      if (!camera.IsInside(pixel, 4.0) || !back ||
          (*back - x_in_cam.head<2>() / x_in_cam.z()).norm() > 1e-6) {
        ok = false;
        break;
      }
      view.points_in_board.push_back(x);
      view.pixels.push_back(pixel + Eigen::Vector2d(noise(rng), noise(rng)));
    }
    if (!ok) continue;
    char name[32];
    std::snprintf(name, sizeof(name), "view_%03zu", views.size());
    view.name = name;
    views.push_back(std::move(view));
    if (cam_from_board) cam_from_board->push_back(pose);
  }
  return views;
}

}  // namespace hoikit
