// Residuals of seed 004 Eq. 5.3 / 5.6 for ceres::TinySolver: every inlier marker's four
// corners, mapped by ref_from_body(delta) and a fixed chain cam_from_ref, projected
// through hoikit's camera model; residual = sqrt(w_k) (predicted - observed) per
// corner k: whitened by the corner's noise model and robustly reweighted
// (body_pose.cc), 0 for a corner left out.
//
// The 6 parameters perturb a start pose (R0, t0): ref_from_body(delta) maps
// X -> exp([w]x) R0 X + t0 + dt with delta = (w, dt), so the rotation needs no
// manifold and the Jacobian at delta = 0 is exact (ceres/rotation.h). Autodiff over 6
// parameters and a dense LM of 6 unknowns make a solve of ~100 residuals cost a few
// tens of microseconds, where a general ceres::Problem spends that on set-up alone.
#pragma once

#include <ceres/rotation.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/camera/camera_models.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

class PoseDeltaResiduals {
 public:
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = 6 };
  static constexpr int kMaxParams = 12;  // the largest camera model (rational)

  struct View {
    CameraModel model = CameraModel::kOpenCV;
    std::array<double, kMaxParams> params{};
    Rigid3d cam_from_ref;
  };
  struct Marker {
    int view = 0;
    std::array<double, 4> sqrt_weight{1.0, 1.0, 1.0, 1.0};  // per corner, 1/pixels
    std::array<Eigen::Vector3d, 4> rotated;  // R0 X_k, reference-frame axes
    std::array<Eigen::Vector2d, 4> observed_px;
  };

  std::vector<View> views;
  std::vector<Marker> markers;
  Eigen::Vector3d t0 = Eigen::Vector3d::Zero();

  int NumResiduals() const { return 8 * static_cast<int>(markers.size()); }

  template <typename T>
  bool operator()(const T* delta, T* residuals) const {
    for (std::size_t m = 0; m < markers.size(); ++m) {
      const Marker& marker = markers[m];
      const View& view = views[marker.view];
      T params[kMaxParams];
      for (int i = 0; i < kMaxParams; ++i) params[i] = T(view.params[i]);
      const Eigen::Quaterniond& q = view.cam_from_ref.rotation;
      for (int k = 0; k < 4; ++k) {
        const T x0[3] = {T(marker.rotated[k].x()), T(marker.rotated[k].y()),
                         T(marker.rotated[k].z())};
        T x[3];
        ceres::AngleAxisRotatePoint(delta, x0, x);
        Eigen::Matrix<T, 3, 1> x_in_ref(x[0] + T(t0.x()) + delta[3],
                                        x[1] + T(t0.y()) + delta[4],
                                        x[2] + T(t0.z()) + delta[5]);
        const Eigen::Matrix<T, 3, 1> x_in_cam =
            q.cast<T>() * x_in_ref + view.cam_from_ref.translation.cast<T>();
        // Behind the camera the projection is meaningless: refuse the step.
        if (!(x_in_cam[2] > T(1e-9))) return false;
        T pixel[2] = {T(0), T(0)};
        ImgFromCamWithModel(view.model, params, x_in_cam.data(), pixel);
        T* r = residuals + 8 * m + 2 * k;
        r[0] = T(marker.sqrt_weight[k]) * (pixel[0] - T(marker.observed_px[k].x()));
        r[1] = T(marker.sqrt_weight[k]) * (pixel[1] - T(marker.observed_px[k].y()));
      }
    }
    return true;
  }

  // The pose for `delta` from the start (R0, t0).
  static Rigid3d Apply(const Rigid3d& start, const double* delta) {
    const Eigen::Vector3d w(delta[0], delta[1], delta[2]);
    const double angle = w.norm();
    const Eigen::Quaterniond dq =
        angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle))
                  : Eigen::Quaterniond::Identity();
    return Rigid3d(dq * start.rotation,
                   start.translation + Eigen::Vector3d(delta[3], delta[4], delta[5]));
  }
};

}  // namespace hoikit
