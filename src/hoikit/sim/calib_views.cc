#include "hoikit/sim/calib_views.h"

#include <array>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"
#include "hoikit/geometry/look_at.h"

namespace hoikit {
namespace {

// The four outer corners of the squares and every inner corner must project inside
// the image with the margin, within the lens' field of view.
bool BoardFits(const Camera& camera, double valid_radius, const CalibViewsOptions& o,
               const Rigid3d& cam_from_board) {
  const double sq = o.board.square_m;
  const double x0 = -sq, y0 = -sq, x1 = o.board.cols * sq, y1 = o.board.rows * sq;
  // Outline of the squares plus the margin's corners.
  std::vector<Eigen::Vector3d> points = SquaresOutline(o.board);
  const double m = o.board_margin_m;
  for (const double x : {x0 - m, x1 + m}) {
    for (const double y : {y0 - m, y1 + m}) points.emplace_back(x, y, 0);
  }
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d x = cam_from_board * p;
    if (x.z() < 0.05) return false;
    if (std::hypot(x.x() / x.z(), x.y() / x.z()) > 0.97 * valid_radius) return false;
    if (!camera.IsInside(camera.ImgFromCam(x), o.edge_margin_px)) {
      // The white border may leave the image by a little; the squares may not.
      if (std::abs(p.x() - (x0 - m)) < 1e-12 || std::abs(p.x() - (x1 + m)) < 1e-12) {
        if (!camera.IsInside(camera.ImgFromCam(x), -0.5 * o.edge_margin_px)) return false;
        continue;
      }
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d> SquaresOutline(const Chessboard& board) {
  const double sq = board.square_m;
  const double x0 = -sq, y0 = -sq, x1 = board.cols * sq, y1 = board.rows * sq;
  std::vector<Eigen::Vector3d> points;
  constexpr int kSamples = 12;
  for (int i = 0; i <= kSamples; ++i) {
    const double f = static_cast<double>(i) / kSamples;
    points.emplace_back(x0 + f * (x1 - x0), y0, 0);
    points.emplace_back(x0 + f * (x1 - x0), y1, 0);
    points.emplace_back(x0, y0 + f * (y1 - y0), 0);
    points.emplace_back(x1, y0 + f * (y1 - y0), 0);
  }
  return points;
}

void CalibViewsOptions::Check() const {
  board.Check();
  HOIKIT_CHECK_OPTION(CalibViewsOptions, views, views >= 1);
  HOIKIT_CHECK_OPTION(CalibViewsOptions, min_distance_m, min_distance_m > 0.05);
  HOIKIT_CHECK_OPTION(CalibViewsOptions, max_distance_m,
                      max_distance_m >= min_distance_m);
  HOIKIT_CHECK_OPTION(CalibViewsOptions, max_tilt_rad,
                      max_tilt_rad >= 0 && max_tilt_rad < 1.4);
}

Quad BoardQuad(const CalibViewsOptions& options) {
  const double sq = options.board.square_m, m = options.board_margin_m;
  Quad q;
  q.origin = Eigen::Vector3d(-sq - m, -sq - m, 0);
  q.axis_u = Eigen::Vector3d::UnitX();
  q.axis_v = Eigen::Vector3d::UnitY();
  q.size_u = (options.board.cols + 1) * sq + 2 * m;
  q.size_v = (options.board.rows + 1) * sq + 2 * m;
  q.texture.albedo = 0.9f;
  q.texture.white = 0.9f;
  q.texture.dark = 0.05f;
  BoardPatch patch;
  patch.cols = options.board.cols;
  patch.rows = options.board.rows;
  patch.square = sq;
  patch.u0 = m;
  patch.v0 = m;
  q.texture.boards.push_back(patch);
  q.body = "board";
  return q;
}

std::vector<Rigid3d> MakeCalibBoardPoses(const Camera& camera, double valid_radius,
                                         const CalibViewsOptions& options,
                                         std::uint64_t seed, int camera_index) {
  options.Check();
  const Eigen::Vector3d centre_in_board(
      (options.board.cols - 1) * options.board.square_m / 2,
      (options.board.rows - 1) * options.board.square_m / 2, 0);
  const Eigen::Vector2d image_centre(camera.cx(), camera.cy());
  std::vector<Rigid3d> poses;
  for (int k = 0; k < options.views; ++k) {
    Rng rng(seed, 3000 + 1000 * static_cast<std::uint64_t>(camera_index) + k);
    // Zones 0..8: centre first, then the four edges and the four corners.
    static constexpr std::array<std::array<int, 2>, 9> kZones = {
        {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}}};
    const auto zone = kZones[k % 9];
    Rigid3d best;
    bool found = false;
    for (int attempt = 0; attempt < 40 && !found; ++attempt) {
      // Off-centre views hold the board farther away (smaller in the image) so that
      // it can be pushed into the image's edges and corners.
      const bool centred = zone[0] == 0 && zone[1] == 0;
      const double near = centred
                              ? options.min_distance_m
                              : 0.5 * (options.min_distance_m + options.max_distance_m);
      const double distance =
          rng.Uniform(near, options.max_distance_m) * (1.0 + 0.08 * attempt);
      const double tilt_x = rng.Uniform(-options.max_tilt_rad, options.max_tilt_rad);
      const double tilt_y = rng.Uniform(-options.max_tilt_rad, options.max_tilt_rad);
      const double roll = rng.Uniform(-0.35, 0.35);
      const Eigen::Vector2d jitter(rng.Uniform(-0.15, 0.15), rng.Uniform(-0.15, 0.15));
      const Eigen::Vector2d direction = Eigen::Vector2d(zone[0], zone[1]) + jitter;
      auto pose_at = [&](double sx, double sy) {
        const Eigen::Vector2d target =
            image_centre + Eigen::Vector2d(sx * direction.x() * camera.width / 2.0,
                                           sy * direction.y() * camera.height / 2.0);
        const auto ray = camera.CamFromImg(target);
        const Eigen::Vector3d z = Eigen::Vector3d(ray->x(), ray->y(), 1).normalized();
        const Eigen::Matrix3d facing = WorldFromCamRotationLookingAt(
            Eigen::Vector3d::Zero(), Eigen::Vector3d(ray->x(), ray->y(), 1),
            -Eigen::Vector3d::UnitY());
        const Eigen::Matrix3d r =
            facing * (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()) *
                      Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY()))
                         .toRotationMatrix();
        return Rigid3d(r, distance * z - r * centre_in_board);
      };
      // Obliquity does not depend on s much; check it at the centre of the zone.
      const Rigid3d probe = pose_at(0.0, 0.0);
      const Eigen::Vector3d normal = probe.RotationMatrix().col(2);
      const Eigen::Vector3d sight = (probe * centre_in_board).normalized();
      if (std::acos(std::min(1.0, normal.dot(sight))) > options.max_obliquity_rad)
        continue;
      if (!BoardFits(camera, valid_radius, options, probe)) continue;
      // Push towards the zone as far as the board still fits: along the diagonal,
      // then along x, then along y, so that it slides into the corner (bisections).
      auto push = [&](double* s, double other, bool along_x) {
        double lo = *s, hi = 1.0;
        auto fits = [&](double v) {
          return BoardFits(camera, valid_radius, options,
                           along_x ? pose_at(v, other) : pose_at(other, v));
        };
        if (fits(hi)) lo = hi;
        for (int i = 0; i < 20 && hi - lo > 2e-3; ++i) {
          const double mid = 0.5 * (lo + hi);
          (fits(mid) ? lo : hi) = mid;
        }
        *s = lo;
      };
      double lo = 0.0, hi = 1.0;
      if (BoardFits(camera, valid_radius, options, pose_at(1.0, 1.0))) lo = 1.0;
      for (int i = 0; i < 20 && hi - lo > 2e-3; ++i) {
        const double mid = 0.5 * (lo + hi);
        (BoardFits(camera, valid_radius, options, pose_at(mid, mid)) ? lo : hi) = mid;
      }
      double sx = lo, sy = lo;
      push(&sx, sy, true);
      push(&sy, sx, false);
      best = pose_at(sx, sy);
      found = true;
    }
    if (!found)
      best = Rigid3d(Eigen::Quaterniond::Identity(),
                     Eigen::Vector3d(0, 0, 1.0) - centre_in_board);
    poses.push_back(best);
  }
  return poses;
}

Scene MakeCalibScene(const CalibViewsOptions& options, const Rigid3d& cam_from_board) {
  Scene scene;
  scene.quads.push_back(BoardQuad(options).Transformed(cam_from_board));
  Quad wall;
  wall.origin = Eigen::Vector3d(-4, -4, 1.5);
  wall.axis_u = Eigen::Vector3d::UnitX();
  wall.axis_v = Eigen::Vector3d::UnitY();
  wall.size_u = wall.size_v = 8.0;
  wall.texture.albedo = 0.35f;
  wall.texture.grain = 0.04f;
  wall.body = "wall";
  scene.quads.push_back(wall);
  scene.ambient = 0.6;
  scene.lights = {{Eigen::Vector3d(0.4, -0.5, 0.1), 0.12},
                  {Eigen::Vector3d(-0.6, 0.2, 0.0), 0.06}};
  scene.light_min_distance = 0.3;
  return scene;
}

}  // namespace hoikit
