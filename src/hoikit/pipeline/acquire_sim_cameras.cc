#include "hoikit/pipeline/acquire_sim_cameras.h"

#include <fmt/format.h>

#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/core/random.h"
#include "hoikit/pipeline/acquire_session.h"
#include "hoikit/pipeline/box_image_seed.h"
#include "hoikit/pipeline/simulate_box_files.h"
#include "hoikit/sim/calib_views.h"
#include "hoikit/sim/render.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

const BoxSessionOptions& Checked(const BoxSessionOptions& options) {
  options.Check();
  return options;
}

std::int64_t Modulo(std::int64_t a, std::int64_t n) { return ((a % n) + n) % n; }

class VirtualCamera final : public CameraSource {
 public:
  VirtualCamera(std::shared_ptr<const VirtualBox> box, int index)
      : box_(std::move(box)), index_(index),
        name_(box_->world().rig.cameras[index].name) {}

  const std::string& Name() const override { return name_; }
  std::string Describe() const override {
    const WideCameraOptions& lens = box_->options().world.lens;
    return fmt::format("virtual {}x{} (box world, seed {})", lens.width, lens.height,
                       box_->options().world.seed);
  }
  cv::Mat Grab(const FrameRequest& request) override { return box_->Render(index_, request); }

 private:
  std::shared_ptr<const VirtualBox> box_;
  int index_;
  std::string name_;
};

// Moves every file under `from` to the same place under `to` (one rename each).
void MoveFiles(const fs::path& from, const fs::path& to) {
  for (const fs::path& file : FilesBelow(from)) {
    const fs::path target = to / file;
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (!ec) fs::rename(from / file, target, ec);
    if (ec) ThrowIo("cannot move the ground truth into place: " + ec.message(), {target.string()});
  }
}

}  // namespace

VirtualBox::VirtualBox(const BoxSessionOptions& options)
    : options_(Checked(options)), world_(MakeBoxWorld(options.world)) {
  const int n = static_cast<int>(world_.rig.cameras.size());
  for (int c = 0; c < n; ++c) {
    rays_.push_back(PrecomputeCameraRays(world_.rig.cameras[c].camera, options_.light,
                                         Mix64(options_.world.seed + 17 * c)));
    board_poses_.push_back(MakeCalibBoardPoses(world_.rig.cameras[c].camera,
                                               rays_[c].valid_radius, options_.calib,
                                               options_.world.seed, c));
  }
}

int VirtualBox::StepAt(std::int64_t position, int steps_per_rev) const {
  const std::int64_t steps = options_.world.steps;
  const std::int64_t p = Modulo(position, steps_per_rev);
  if ((p * steps) % steps_per_rev != 0) {
    ThrowUsage(fmt::format("the virtual cameras' world has {} steps per revolution; "
                           "gripper position {} of {} is not one of them",
                           steps, position, steps_per_rev),
               "choose --steps dividing the device's steps per revolution");
  }
  return static_cast<int>(p * steps / steps_per_rev);
}

int VirtualBox::NearestStep(std::int64_t position, int steps_per_rev) const {
  const std::int64_t steps = options_.world.steps;
  const double k = static_cast<double>(Modulo(position, steps_per_rev)) * steps / steps_per_rev;
  return static_cast<int>(std::llround(k) % steps);
}

cv::Mat VirtualBox::Render(int camera, const FrameRequest& request) const {
  const RigCamera& cam = world_.rig.cameras[camera];
  if (request.kind == FrameKind::kCalibration) {
    if (request.index < 0 || request.index >= options_.calib.views) {
      ThrowUsage(fmt::format("the virtual cameras have {} calibration views, not {}",
                             options_.calib.views, request.index + 1));
    }
    const Scene scene = MakeCalibScene(options_.calib, board_poses_[camera][request.index]);
    return RenderImage(scene, rays_[camera], Rigid3d(), options_.render,
                       BoxImageSeed(options_.world.seed, 1, camera, request.index));
  }
  const int step = request.kind == FrameKind::kCapture
                       ? StepAt(request.position, request.steps_per_rev)
                       : NearestStep(request.position, request.steps_per_rev);
  // Capture images use the capture stream of their step; other frames one of their own.
  const int kind = request.kind == FrameKind::kCapture ? 2 : 3;
  const int index = request.kind == FrameKind::kCapture ? step : request.index;
  return RenderImage(world_.SceneAtStep(step), rays_[camera], cam.cam_from_rig,
                     options_.render, BoxImageSeed(options_.world.seed, kind, camera, index));
}

SessionSpec VirtualBox::WriteTruth(const SessionLayout& layout, int calib_views) const {
  const fs::path staging = layout.root / ".acquire_truth";
  std::error_code ec;
  fs::remove_all(staging, ec);
  const SessionLayout staged(staging);
  WriteSessionFiles(staged, world_, options_.calib, options_.source);
  if (calib_views > 0) {
    for (std::size_t c = 0; c < world_.rig.cameras.size(); ++c) {
      const std::vector<Rigid3d> poses(board_poses_[c].begin(),
                                       board_poses_[c].begin() + calib_views);
      WriteBoardPoses(staged, world_.rig.cameras[c].name, poses);
    }
  }
  MoveFiles(staged.MarkersDir(), layout.MarkersDir());
  MoveFiles(staged.GroundTruth().dir, layout.GroundTruth().dir);
  SessionSpec spec = ReadSessionSpec(staged.SessionYaml());
  spec.description =
      "Acquired with hoikit acquire from the simulator's virtual cameras (the synthetic "
      "acquisition box of seed 004 §4); greyscale 8-bit PNG images.";
  fs::remove_all(staging, ec);
  return spec;
}

CameraSources MakeVirtualCameras(std::shared_ptr<const VirtualBox> box) {
  CameraSources cameras;
  for (std::size_t c = 0; c < box->world().rig.cameras.size(); ++c) {
    cameras.push_back(std::make_unique<VirtualCamera>(box, static_cast<int>(c)));
  }
  return cameras;
}

}  // namespace hoikit
