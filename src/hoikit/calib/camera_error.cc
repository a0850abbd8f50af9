#include "hoikit/calib/camera_error.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

IntrinsicsError CompareIntrinsics(const Camera& truth, const Camera& estimate,
                                  double step_px) {
  IntrinsicsError error;
  error.fx_rel_err = std::abs(estimate.fx() - truth.fx()) / truth.fx();
  error.fy_rel_err = std::abs(estimate.fy() - truth.fy()) / truth.fy();
  error.cx_err_px = std::abs(estimate.cx() - truth.cx());
  error.cy_err_px = std::abs(estimate.cy() - truth.cy());
  // The estimated distortion behind the true K.
  Camera mixed = estimate;
  for (int i = 0; i < 4; ++i) mixed.params[i] = truth.params[i];
  auto visit = [&](double u, double v) {
    const Eigen::Vector2d pixel(u, v);
    const auto ray = truth.CamFromImg(pixel);
    if (!ray) return;
    const Eigen::Vector3d x_in_cam(ray->x(), ray->y(), 1.0);
    error.dist_max_px =
        std::max(error.dist_max_px, (mixed.ImgFromCam(x_in_cam) - pixel).norm());
    error.reproj_max_px =
        std::max(error.reproj_max_px, (estimate.ImgFromCam(x_in_cam) - pixel).norm());
  };
  const double right = truth.width - 0.5, bottom = truth.height - 0.5;
  for (double v = -0.5; v < bottom; v += step_px) {
    for (double u = -0.5; u < right; u += step_px) visit(u, v);
    visit(right, v);
  }
  for (double u = -0.5; u < right; u += step_px) visit(u, bottom);
  visit(right, bottom);
  return error;
}

PoseError ComparePoses(const Rigid3d& cam_from_box_true,
                       const Rigid3d& cam_from_box_est) {
  PoseError error;
  error.rot_err_deg =
      RotationDistance(cam_from_box_true, cam_from_box_est) * 180.0 / M_PI;
  error.trans_err_mm = TranslationDistance(cam_from_box_true, cam_from_box_est) * 1e3;
  error.center_err_mm =
      (cam_from_box_true.Inverse().translation - cam_from_box_est.Inverse().translation)
          .norm() *
      1e3;
  return error;
}

}  // namespace hoikit
