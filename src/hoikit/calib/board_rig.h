// Extrinsics from a shared board: several cameras see the same board at
// the same moments (views with the same name); every camera's pose relative to the
// first (reference) camera comes from a joint bundle adjustment over the board poses,
// the intrinsics and the extrinsics.
//
// Initialisation: each moment seen by two cameras gives cam_b_from_cam_a =
// cam_b_from_board * (cam_a_from_board)^-1 from the per-camera calibrations; the
// camera graph is walked breadth-first from the reference and each edge takes the
// medoid (least summed rotation and translation distance) of its per-moment
// estimates. A chessboard's corner order can come out rotated by 180 degrees in one
// camera and not another; both orders are tried per moment and the one agreeing with
// the medoid is used. Cameras that never see the board together with a connected
// camera are reported and left out.
//
// Moment consistency (docs/calibration.md): views that are not of the same moment
// (mis-paired file names, unsynchronised cameras) admit no common board pose, and
// the adjustment then leaves residuals far above those of each camera calibrated
// alone. After the adjustment, a camera's view of a shared moment (one seen by two or
// more connected cameras) disagrees when its reprojection RMS exceeds both
// max_view_rms_factor x that camera's RMS calibrated alone and min_disagreement_px.
// While some view disagrees, the worst moments (those at least half as far over
// their threshold as the worst) are left out and the rig adjusted again: a few bad
// moments drag the rig and so the good ones' residuals, which recover once the bad
// ones are out. The rig is rejected (`rejection` says why and names the worst
// moments; nothing of it should be written) when the agreeing moments would no longer
// be a strict majority of the shared moments.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hoikit/core/error_stats.h"
#include "hoikit/calib/intrinsics.h"
#include "hoikit/markers/calibration_board.h"

namespace hoikit {

// One camera of the rig: its views (named by moment) and its own calibration.
struct BoardRigCamera {
  std::string name;
  std::vector<BoardView> views;  // pixels and their board points (any subset of corners)
  IntrinsicsSummary intrinsics;  // from CalibrateIntrinsics on `views`
};

struct BoardRigOptions {
  double huber_px = 1.0;  // Huber loss scale of the bundle adjustment, pixels
  bool refine_intrinsics = true;
  int max_iterations = 200;
  int num_threads = 1;
  // Moment consistency (file comment). The defaults are the outlier-view rule of the
  // per-camera calibration (intrinsics.h: 3 x, 0.5 px): a view the rig fits that much
  // worse than the camera alone fits its views is not explained by corner noise.
  double max_view_rms_factor = 3.0;   // >= 1, times the camera's RMS alone
  double min_disagreement_px = 0.5;   // >= 0, pixels (RMS of the view's corners)

  void Check() const;
};

struct BoardRigView {
  double rms_px = 0.0;     // reprojection RMS of the view's corners, pixels
  // The rig's board pose of the moment in this camera, for the camera's own corner
  // order (as BoardView::pixels and ViewResult::cam_from_board).
  Rigid3d cam_from_board;
};

struct BoardRigCameraResult {
  std::string name;
  bool connected = false;  // shares moments (directly or through others) with the ref
  Camera camera;           // refined intrinsics (as given when !connected)
  Rigid3d cam_from_ref;    // identity for the reference camera
  double baseline_m = 0.0;  // distance of the camera centre from the reference's
  int shared_views = 0;     // moments seen together with another connected camera
  ErrorStats stats;         // per-corner errors after the adjustment
  // Each of the camera's views in the adjustment, by moment; views of moments left
  // out are absent.
  std::map<std::string, BoardRigView> views;
};

// How well one shared moment's views agree through the rig (its worst view).
struct BoardRigMoment {
  std::string name;        // the moment (the views' name)
  int num_cameras = 0;     // connected cameras seeing it
  bool used = true;        // false: left out because its views disagree
  std::string camera;      // the camera of the worst view
  double rms_px = 0.0;     // that view's reprojection RMS in the rig, pixels
  double alone_rms_px = 0.0;  // that camera's RMS calibrated alone, pixels
  // rms_px over the view's threshold, max(max_view_rms_factor x alone_rms_px,
  // min_disagreement_px): above 1 the views disagree.
  double disagreement = 0.0;
  // The relative pose this moment alone implies between `camera` and the first
  // connected camera seeing it (`other`), against the rig's: the angle (degrees) and
  // the distance of the translations (metres).
  std::string other;
  double rotation_deg = 0.0;
  double translation_m = 0.0;
};

struct BoardRigSummary {
  std::vector<BoardRigCameraResult> cameras;  // input order; cameras[0] is the ref
  std::vector<std::string> unconnected;       // names of cameras left out
  int num_moments = 0;                        // board poses estimated
  ErrorStats stats;                           // all cameras
  bool converged = false;
  // Every shared moment of the input, worst (largest disagreement) first; those left
  // out have used = false.
  std::vector<BoardRigMoment> moments;
  // Not empty: the views do not show one board pose per moment through any rig; the
  // cameras' poses above are meaningless. Names the worst moments.
  std::string rejection;
  bool Accepted() const { return rejection.empty(); }
  int NumMomentsLeftOut() const;
};

// Throws Error(kBadInput) with fewer than two cameras or when the reference shares no
// moment with any camera. Disagreeing views are a result (`rejection`), not an error.
BoardRigSummary CalibrateBoardRig(const std::vector<BoardRigCamera>& cameras,
                                  const CalibrationBoard& board, const BoardRigOptions& options);

}  // namespace hoikit
