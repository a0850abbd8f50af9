// A multi-camera rig calibrated with a shared chessboard (the way users without a
// marker box calibrate), as a synthetic world with exact ground truth: 2-8 cameras on
// an arc converging on a working volume, each with its own lens, and a chessboard
// moved through the volume. Every camera captures every moment (synchronised frames),
// so a moment's images share one file name; the board is fully in view in some
// cameras and not others.
//
// Frames: the reference frame "ref" is the first camera's (OpenCV: x right, y down,
// z forward); cam_from_ref of camera 0 is the identity. The stage frame used to lay
// the rig out has its origin at the centre of the working volume, y down (gravity),
// and the cameras on an arc in front of it at negative z.
//
// Moments are of two kinds, interleaved one shared to two coverage moments:
// - shared: the board anywhere in the working volume, facing the cameras' centroid
//   with a random tilt; placed (retrying) so that every camera sees all of it when it
//   can, at least two cameras otherwise. These tie the cameras together.
// - coverage: the board held close to one camera and pushed into one of the eight
//   outer zones of its image (MakeCalibBoardPoses), where a wide lens distorts most;
//   its neighbours may see it too, far cameras usually do not.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/camera/rig.h"
#include "hoikit/markers/calibration_board.h"
#include "hoikit/sim/calib_views.h"
#include "hoikit/sim/scene.h"
#include "hoikit/sim/wide_camera.h"

namespace hoikit {

struct BoardRigWorldOptions {
  std::uint64_t seed = 1;
  int cameras = 4;   // 2..8, named cam0, cam1, ...
  int moments = 48;  // board positions, i.e. images per camera
  // The nominal lens (box world's GoPro-like wide lens); camera i varies it with the
  // i-th lens profile (see docs/sim_board_rig.md): focal length x {1, 1.25, 1.1, 1.4},
  // radial coefficients x {1, 0.7, 0.85, 0.55}, then the per-camera variation.
  WideCameraOptions lens;
  double arc_radius_m = 0.8;  // camera centres from the working volume's centre
  // Angle between the first and the last camera seen from the volume's centre
  // (radians); 0.9 rad with 4 cameras gives baselines 0.24 / 0.47 / 0.70 m.
  double arc_span_rad = 0.9;
  // Half extents of the working volume (stage frame x, y, z), metres, where the
  // shared moments put the board's centre.
  double volume_half_x_m = 0.22, volume_half_y_m = 0.12, volume_half_z_m = 0.15;
  double shared_max_tilt_rad = 0.45;  // about the board's x and y axes
  // The board, its border, and the coverage moments' distances from the camera.
  CalibViewsOptions board{Chessboard{9, 6, 0.03}, 0.02, 24, 0.3, 0.65};
  // Another board to move instead of board.board (a ChArUco board or an AprilGrid,
  // markers/calibration_board.h). The moments are placed for the chessboard that
  // covers its pattern (sim/board_texture.h, ChessboardProxy), which replaces
  // board.board, so views where that chessboard is cut show the board in part.
  std::optional<CalibrationBoard> target;

  // The board moved: `target`, or board.board.
  CalibrationBoard Target() const { return target ? *target : board.board; }

  void Check() const;
};

// One moment: where the board is and which cameras see all of its corners.
struct BoardMoment {
  Rigid3d ref_from_board;       // the frame of options.Target() (CornerInBoard's)
  int target_camera = -1;       // the camera a coverage moment was placed for; -1 shared
  std::vector<bool> full_view;  // per camera: every corner visible (of the proxy)
};

struct BoardRigWorld {
  BoardRigWorldOptions options;
  Rig rig;                           // names cam0.., cam_from_rig = cam_from_ref
  Rigid3d ref_from_stage;            // the layout frame (see above)
  std::vector<double> valid_radius;  // per camera, the lens' field of view limit
  std::vector<BoardMoment> moments;
  Scene room;  // the room around the rig (ref frame), without the board

  // The room with the board of `moment`, ref frame.
  Scene SceneAtMoment(int moment) const;
};

// Deterministic in options (seed included). Throws Error(kUsage) on invalid options.
BoardRigWorld MakeBoardRigWorld(const BoardRigWorldOptions& options);

// True when every inner corner and the outline of the squares of the board at
// `cam_from_board` project inside the image (margin `margin_px`), in the lens' field
// of view, and the board faces the camera with at most 60 degrees of obliquity.
bool BoardFullyInView(const Camera& camera, double valid_radius, const Chessboard& board,
                      const Rigid3d& cam_from_board, double margin_px);

}  // namespace hoikit
