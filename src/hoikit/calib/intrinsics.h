// Intrinsic calibration of one camera from views of a planar target (seed 004 §5.2.1,
// seed 003 B.1): OpenCV's calibrateCamera (or cv::fisheye::calibrate) initialises, then
// a Ceres bundle adjustment over all views with a robust loss refines the camera
// parameters and every view's board pose together.
//
// Outlier views are rejected by this rule: after a refinement, a view whose RMS
// reprojection error exceeds both outlier_view_factor x the median view RMS and
// outlier_view_min_rms_px is dropped, and the remaining views are refined again (at
// most max_rejection_rounds times). A view whose points mostly fall behind the camera
// at its initial pose is dropped before refinement.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/calib/coverage.h"
#include "hoikit/core/error_stats.h"
#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// One view of the target: detected pixels and the matching target points.
struct BoardView {
  std::string name;                              // e.g. the image's file name
  std::vector<Eigen::Vector3d> points_in_board;  // metres, z = 0 for a planar target
  std::vector<Eigen::Vector2d> pixels;           // detections, same order and size
};

struct IntrinsicsOptions {
  CameraModel model = CameraModel::kOpenCV;  // distortion model to estimate
  int min_views = 5;                         // fewer usable views is an error
  // Huber loss scale in pixels: residuals above it count linearly, so a few bad
  // corners cannot pull the solution. Above the subpixel noise of a good detector.
  double huber_px = 1.0;
  // Outlier-view rule (see the file comment).
  double outlier_view_factor = 3.0;
  double outlier_view_min_rms_px = 0.5;
  int max_rejection_rounds = 3;
  int max_iterations = 200;  // Ceres iterations per refinement
  int num_threads = 1;       // Ceres threads (callers parallelise over cameras)
  CoverageOptions coverage;

  void Check() const;
};

struct ViewResult {
  std::string name;
  int num_points = 0;
  bool used = false;          // false when rejected
  std::string reject_reason;  // why it was rejected, empty when used
  double rms_px = 0.0;        // RMS reprojection error at the final camera
  Rigid3d cam_from_board;     // the view's board pose
};

struct IntrinsicsSummary {
  Camera camera;                  // the calibrated camera
  double init_rms_px = 0.0;       // RMS of OpenCV's initial calibration (its views)
  std::string init_method;        // which OpenCV routine initialised
  ErrorStats stats;               // per-corner errors over the used views (Table 6.1)
  std::vector<ViewResult> views;  // in input order
  int views_used = 0;
  int views_rejected = 0;
  CoverageSummary coverage;  // of the used views' corners
  // The covariance of camera.params at the solution (their order: fx, fy, cx, cy, then
  // the distortion coefficients; px² for fx..cy), scaled by the residuals' a-posteriori
  // variance; empty when the problem was singular. Its 1σ over the image is
  // calib/projection_uncertainty.h's MapProjectionSigma.
  Eigen::MatrixXd params_covariance;
  // 1-sigma (pixels) of the projection at the image's corner pixels, where the
  // distortion is extrapolated (calib/projection_uncertainty.h); 0 when unknown.
  double corner_sigma_px = 0.0;
  std::vector<std::string> warnings;
  int iterations = 0;      // Ceres iterations, all refinements
  bool converged = false;  // the last refinement reached a convergence criterion

  // One line: model, RMS, views used / rejected, fx fy cx cy.
  std::string BriefReport() const;
};

// Calibrates a camera of `width` x `height` pixels. Throws Error(kBadInput) when fewer
// than options.min_views views are usable or the views are malformed (sizes differ,
// fewer than 6 points, non-finite values).
IntrinsicsSummary CalibrateIntrinsics(const std::vector<BoardView>& views, int width,
                                      int height, const IntrinsicsOptions& options);

}  // namespace hoikit
