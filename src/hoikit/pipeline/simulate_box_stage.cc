#include "hoikit/pipeline/simulate_box_stage.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/random.h"
#include "hoikit/io/base/png_file.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/box_image_seed.h"
#include "hoikit/pipeline/simulate_box_files.h"
#include "hoikit/pipeline/stage_clock.h"
#include "hoikit/sim/visible_corners.h"

namespace hoikit {
namespace {

using Clock = std::chrono::steady_clock;


}  // namespace

std::uint64_t BoxImageSeed(std::uint64_t seed, int kind, int camera, int index) {
  return Mix64(seed * 1000003ULL + static_cast<std::uint64_t>(kind) * 7919ULL +
               static_cast<std::uint64_t>(camera) * 104729ULL +
               static_cast<std::uint64_t>(index));
}

void BoxSessionOptions::Check() const {
  world.Check();
  calib.Check();
  render.Check();
  light.Check();
  HOIKIT_CHECK_OPTION(BoxSessionOptions, png_compression,
                      png_compression >= 0 && png_compression <= 9);
}

BoxSessionSummary WriteBoxSession(const std::filesystem::path& root,
                                  const BoxSessionOptions& options) {
  options.Check();
  const Clock::time_point start = Clock::now();
  BoxSessionSummary summary;
  const SessionLayout layout(root);

  // World and the small files first: an unwritable folder fails before any rendering.
  const BoxWorld world = MakeBoxWorld(options.world);
  WriteSessionFiles(layout, world, options.calib, options.source);
  const int num_cameras = static_cast<int>(world.rig.cameras.size());
  summary.cameras = num_cameras;
  summary.steps = options.world.steps;
  summary.calib_views = options.calib.views;
  summary.min_normal_force_n = 1e300;
  for (const GraspForces& f : world.forces) {
    for (const double n : f.normal_n) {
      summary.min_normal_force_n = std::min(summary.min_normal_force_n, n);
    }
  }
  summary.seconds_world = SecondsSince(start);

  Clock::time_point t = Clock::now();
  std::vector<CameraRays> rays(num_cameras);
  for (int c = 0; c < num_cameras; ++c) {
    rays[c] = PrecomputeCameraRays(world.rig.cameras[c].camera, options.light,
                                   Mix64(options.world.seed + 17 * c));
  }
  summary.seconds_rays = SecondsSince(t);

  std::atomic<std::size_t> bytes{0}, supersampled{0}, marker_corners{0}, board_corners{0};
  auto finish_image = [&](const std::filesystem::path& path, const cv::Mat& image,
                          const RenderStats& stats) {
    bytes += WritePng(path, image, options.png_compression);
    supersampled += stats.pixels_supersampled;
    if (options.on_image) options.on_image();
  };

  // Calibration views: per camera, board poses then one image per view.
  t = Clock::now();
  std::vector<std::vector<Rigid3d>> board_poses(num_cameras);
  for (int c = 0; c < num_cameras; ++c) {
    board_poses[c] =
        MakeCalibBoardPoses(world.rig.cameras[c].camera, rays[c].valid_radius,
                            options.calib, options.world.seed, c);
    WriteBoardPoses(layout, world.rig.cameras[c].name, board_poses[c]);
  }
  const int views = options.calib.views;
  ParallelFor(0, static_cast<std::size_t>(num_cameras) * views, [&](std::size_t task) {
    const int c = static_cast<int>(task) / views, v = static_cast<int>(task) % views;
    const RigCamera& cam = world.rig.cameras[c];
    const Scene scene = MakeCalibScene(options.calib, board_poses[c][v]);
    RenderStats stats;
    const cv::Mat image = RenderImage(scene, rays[c], Rigid3d(), options.render,
                                      BoxImageSeed(options.world.seed, 1, c, v), &stats);
    std::vector<BoardCornerPx> corners;
    const Eigen::Vector3d normal = -board_poses[c][v].RotationMatrix().col(2);
    for (int i = 0; i < options.calib.board.NumCorners(); ++i) {
      Eigen::Vector2d pixel;
      if (IsPointVisible(scene, Rigid3d(), cam.camera, rays[c].valid_radius,
                         board_poses[c][v] * options.calib.board.CornerInBoard(i), normal,
                         &pixel)) {
        corners.push_back({i, pixel});
      }
    }
    board_corners += corners.size();
    WriteBoardCornersCsv(layout.TrueCalibCorners(cam.name, v), corners);
    finish_image(layout.CalibImage(cam.name, v), image, stats);
  });
  summary.seconds_calib = SecondsSince(t);

  // Capture: one image per step and camera.
  t = Clock::now();
  const int steps = options.world.steps;
  std::vector<Scene> scenes(steps);
  for (int k = 0; k < steps; ++k) scenes[k] = world.SceneAtStep(k);
  ParallelFor(0, static_cast<std::size_t>(steps) * num_cameras, [&](std::size_t task) {
    const int k = static_cast<int>(task) / num_cameras;
    const int c = static_cast<int>(task) % num_cameras;
    const RigCamera& cam = world.rig.cameras[c];
    RenderStats stats;
    const cv::Mat image =
        RenderImage(scenes[k], rays[c], cam.cam_from_rig, options.render,
                    BoxImageSeed(options.world.seed, 2, c, k), &stats);
    std::vector<CornerPixel> visible;
    const double valid = rays[c].valid_radius;
    AppendVisibleMarkerCorners(scenes[k], cam.cam_from_rig, cam.camera, valid,
                               world.box_markers, Rigid3d(), &visible);
    AppendVisibleMarkerCorners(scenes[k], cam.cam_from_rig, cam.camera, valid,
                               world.object_markers, world.box_from_object[k], &visible);
    for (int f = 0; f < 4; ++f) {
      AppendVisibleMarkerCorners(
          scenes[k], cam.cam_from_rig, cam.camera, valid,
          world.fingertip_markers.Part(kFingerNames[f]),
          world.box_from_object[k] * world.object_from_finger[k][f], &visible);
    }
    std::vector<MarkerCornerPx> corners;
    for (const CornerPixel& p : visible) corners.push_back({p.id, p.corner, p.pixel});
    marker_corners += corners.size();
    WriteMarkerCornersCsv(layout.TrueCaptureCorners(k, cam.name), corners);
    finish_image(layout.CaptureImage(k, cam.name), image, stats);
  });
  summary.seconds_capture = SecondsSince(t);

  summary.images = num_cameras * (views + steps);
  summary.bytes_written = bytes;
  summary.pixels_supersampled = supersampled;
  summary.marker_corners = marker_corners;
  summary.board_corners = board_corners;
  summary.seconds_total = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
