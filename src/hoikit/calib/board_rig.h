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
#pragma once

#include <string>
#include <vector>

#include "hoikit/core/error_stats.h"
#include "hoikit/calib/intrinsics.h"
#include "hoikit/markers/chessboard.h"

namespace hoikit {

// One camera of the rig: its views (named by moment) and its own calibration.
struct BoardRigCamera {
  std::string name;
  std::vector<BoardView> views;  // pixels in Chessboard::CornerInBoard order
  IntrinsicsSummary intrinsics;  // from CalibrateIntrinsics on `views`
};

struct BoardRigOptions {
  double huber_px = 1.0;  // Huber loss scale of the bundle adjustment, pixels
  bool refine_intrinsics = true;
  int max_iterations = 200;
  int num_threads = 1;

  void Check() const;
};

struct BoardRigCameraResult {
  std::string name;
  bool connected = false;  // shares moments (directly or through others) with the ref
  Camera camera;           // refined intrinsics (as given when !connected)
  Rigid3d cam_from_ref;    // identity for the reference camera
  double baseline_m = 0.0;  // distance of the camera centre from the reference's
  int shared_views = 0;     // moments seen together with another connected camera
  ErrorStats stats;         // per-corner errors after the adjustment
};

struct BoardRigSummary {
  std::vector<BoardRigCameraResult> cameras;  // input order; cameras[0] is the ref
  std::vector<std::string> unconnected;       // names of cameras left out
  int num_moments = 0;                        // board poses estimated
  ErrorStats stats;                           // all cameras
  bool converged = false;
};

// Throws Error(kBadInput) with fewer than two cameras or when the reference shares no
// moment with any camera.
BoardRigSummary CalibrateBoardRig(const std::vector<BoardRigCamera>& cameras,
                                  const Chessboard& board, const BoardRigOptions& options);

}  // namespace hoikit
