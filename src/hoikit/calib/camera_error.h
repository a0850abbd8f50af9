// How far an estimated camera is from the true one, in the terms the calibration targets use:
// relative focal-length errors, principal-point errors in pixels, and the largest pixel
// displacement between the true and the estimated distortion over the image.
#pragma once

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct IntrinsicsError {
  double fx_rel_err = 0.0;  // |fx_est - fx_true| / fx_true
  double fy_rel_err = 0.0;
  double cx_err_px = 0.0;  // |cx_est - cx_true|, pixels
  double cy_err_px = 0.0;
  // Distortion alone: over a grid of pixels p of the true image, the ray x through p
  // (true camera) is distorted by the estimated coefficients and mapped with the TRUE
  // K; the largest distance to p, pixels. Zero iff the distortions agree.
  double dist_max_px = 0.0;
  // Everything together: the same ray projected by the whole estimated camera; the
  // largest distance to p, pixels (what an application would see).
  double reproj_max_px = 0.0;
};

// Compares `estimate` with `truth` on a grid with `step_px` spacing (and the image's
// corners). The two cameras may use different models.
IntrinsicsError CompareIntrinsics(const Camera& truth, const Camera& estimate,
                                  double step_px = 8.0);

struct PoseError {
  double rot_err_deg = 0.0;   // angle of truth^-1 * estimate, degrees
  double trans_err_mm = 0.0;  // distance between the translations, millimetres
  // Distance between the two camera centres (box frame), millimetres.
  double center_err_mm = 0.0;
};

PoseError ComparePoses(const Rigid3d& cam_from_box_true, const Rigid3d& cam_from_box_est);

}  // namespace hoikit
