// The simulator's virtual cameras for `hoikit acquire --cameras sim`: the four cameras
// of the synthetic acquisition box (sim/box_world.h) render the box world at the
// gripper's position, so that an acquisition against `hoikit device-sim` writes a
// session with ground truth that `hoikit run` and `hoikit compare` process.
//
// The world exists at its rotation steps only (BoxWorld::SceneAtStep): a capture at
// motor position p renders step k = p * steps / steps_per_rev, which must be whole
// (so --steps must divide the device's STEPS_PER_REV, 3200 for the box: 20 steps of
// 160); a snapshot or video frame renders the nearest step. Calibration view v renders
// each camera's chessboard view v (sim/calib_views.h). Images use the noise streams of
// `hoikit simulate box` (kind 1 calibration, 2 capture; per camera and index), so a
// virtual acquisition's images equal those of the simulated session of the same seed,
// steps and views (tested), and an image re-rendered after a resume is the same.
#pragma once

#include <memory>
#include <vector>

#include "hoikit/acquire/camera_source.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/simulate_box_stage.h"
#include "hoikit/sim/box_world.h"
#include "hoikit/sim/camera_rays.h"

namespace hoikit {

class VirtualBox {
 public:
  // Builds the world (options.world.steps steps) and each camera's rays and chessboard
  // poses (options.calib.views views). Checks the options.
  explicit VirtualBox(const BoxSessionOptions& options);

  const BoxWorld& world() const { return world_; }
  const BoxSessionOptions& options() const { return options_; }

  // The world's step at `position` motor steps of `steps_per_rev` (modulo one
  // revolution). Throws Error(kUsage) when the position is not one of its steps.
  int StepAt(std::int64_t position, int steps_per_rev) const;
  // The nearest step.
  int NearestStep(std::int64_t position, int steps_per_rev) const;
  // Camera `camera`'s image for `request`.
  cv::Mat Render(int camera, const FrameRequest& request) const;

  // markers/*.csv and ground_truth/ (intrinsics, rig, object and fingertip poses, mass
  // properties, contact forces; with `calib_views` > 0 the board poses of the
  // calibration views), written by the box simulation's own writers
  // (pipeline/simulate_box_files.h) into a staging folder inside the session and moved
  // into place file by file (each a rename). Returns the session.yaml the world
  // describes (cameras, image size, markers, board, fingertips; synthetic; num_steps
  // and calib_views as the options give them). Throws Error(kIo) naming a path that
  // cannot be written.
  SessionSpec WriteTruth(const SessionLayout& layout, int calib_views) const;

 private:
  BoxSessionOptions options_;
  BoxWorld world_;
  std::vector<CameraRays> rays_;
  std::vector<std::vector<Rigid3d>> board_poses_;  // per camera, cam_from_board per view
};

// One source per camera of the box, in the rig's order (left, right, top, front).
CameraSources MakeVirtualCameras(std::shared_ptr<const VirtualBox> box);

}  // namespace hoikit
