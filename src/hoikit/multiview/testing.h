// Test and benchmark fixtures: a ring of cameras around the origin and detections of
// known points with noise and gross errors. Deterministic for a given seed.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "hoikit/camera/rig.h"
#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/multiview/evaluation.h"
#include "hoikit/multiview/view_set.h"

namespace hoikit::testing {

// `n` cameras on a circle of `radius` metres at alternating heights, looking at the
// origin; 1920 x 1200 pixels, f = 1400 px, radial distortion k1 = `k1`.
inline Rig RingRig(int n, double radius = 1.2, double k1 = -0.05) {
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    const Eigen::Vector3d center(radius * std::cos(angle), radius * std::sin(angle),
                                 i % 2 == 0 ? 0.5 : 0.9);
    const Eigen::Vector3d z = (-center).normalized();  // optical axis to the origin
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d rig_from_cam_rotation;
    rig_from_cam_rotation << x, y, z;
    const Eigen::Matrix3d r = rig_from_cam_rotation.transpose();
    RigCamera camera;
    camera.name = "cam" + std::to_string(i);
    camera.camera =
        Camera::Pinhole(CameraModel::kOpenCV, 1920, 1200, 1400, 1400, 959.5, 599.5);
    camera.camera.SetDistortion({k1, 0.01, 0.0, 0.0, 0.0});
    camera.cam_from_rig = Rigid3d(r, -r * center);
    rig.cameras.push_back(camera);
  }
  return rig;
}

struct SyntheticBatch {
  PointBatch batch;
  TriangulationTruth truth;
};

// `num_points` points uniform in a 0.4 m cube at the origin, seen by every view with
// Gaussian noise `sigma_px` per axis; each detection is a gross error with probability
// `gross_fraction`, displaced by 12-150 px in a random direction.
inline SyntheticBatch MakeBatch(const ViewSet& views, int num_points, double sigma_px,
                                double gross_fraction, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> cube(-0.2, 0.2), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma_px);
  SyntheticBatch out;
  for (int p = 0; p < num_points; ++p) {
    const Eigen::Vector3d x(cube(rng), cube(rng), cube(rng));
    out.truth.points.push_back(x);
    for (int v = 0; v < views.size(); ++v) {
      Eigen::Vector2d pixel;
      if (!ProjectToView(views.views[v], x, &pixel)) continue;
      pixel += Eigen::Vector2d(noise(rng), noise(rng));
      const bool gross = unit(rng) < gross_fraction;
      if (gross) {
        const double angle = 2.0 * std::numbers::pi * unit(rng);
        pixel += (12.0 + 138.0 * unit(rng)) *
                 Eigen::Vector2d(std::cos(angle), std::sin(angle));
      }
      ViewObservation o;
      if (!MakeObservation(views, v, pixel, 0.5 + 0.5 * unit(rng), &o)) continue;
      out.batch.observations.push_back(o);
      out.truth.gross.push_back(gross);
    }
    out.batch.EndPoint();
  }
  return out;
}

}  // namespace hoikit::testing
