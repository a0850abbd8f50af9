#include "hoikit/pipeline/simulate_board_rig_stage.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string_view>
#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/random.h"
#include "hoikit/io/base/png_file.h"
#include "hoikit/io/calibration/board_visibility_csv.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/session/board_rig_folder.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/pipeline/stage_clock.h"
#include "hoikit/sim/visible_corners.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

BoardRigDescription Describe(const BoardRigWorld& world, const std::string& source) {
  const BoardRigWorldOptions& o = world.options;
  BoardRigDescription d;
  d.source = source;
  d.seed = o.seed;
  d.board = o.Target();
  d.board_margin_m = o.board.board_margin_m;
  d.cameras = world.rig.Names();
  d.image_width = o.lens.width;
  d.image_height = o.lens.height;
  d.moments = o.moments;
  return d;
}

void WriteGroundTruth(const BoardRigFolder& folder, const BoardRigWorld& world) {
  RigFile rig;
  rig.rig = world.rig;
  rig.frame = "ref";
  WriteRigYaml(folder.TrueRig(), rig);
  for (const RigCamera& cam : world.rig.cameras) {
    WriteIntrinsicsYaml(folder.TrueIntrinsics(cam.name), cam.camera);
  }
  PoseSequence poses;
  poses.transform = "ref_from_board";
  poses.num_steps = static_cast<int>(world.moments.size());
  for (std::size_t k = 0; k < world.moments.size(); ++k) {
    poses.Set(static_cast<int>(k), world.moments[k].ref_from_board);
  }
  WritePosesYaml(folder.TrueBoardPoses(), poses);
}

}  // namespace

void BoardRigSessionOptions::Check() const {
  world.Check();
  render.Check();
  light.Check();
  HOIKIT_CHECK_OPTION(BoardRigSessionOptions, png_compression,
                      png_compression >= 0 && png_compression <= 9);
}

fs::path BoardRigImage(const fs::path& root, const std::string& camera, int moment) {
  return BoardRigFolder(root).Image(camera, moment);
}

BoardRigSessionSummary WriteBoardRigSession(const fs::path& root,
                                            const BoardRigSessionOptions& options) {
  options.Check();
  const Clock::time_point start = Clock::now();
  const BoardRigWorld world = MakeBoardRigWorld(options.world);
  const int n = static_cast<int>(world.rig.cameras.size());
  const int moments = static_cast<int>(world.moments.size());
  const BoardRigFolder folder(root);
  WriteBoardRigDescription(folder.Description(), Describe(world, options.source));
  WriteGroundTruth(folder, world);

  BoardRigSessionSummary summary;
  summary.cameras = n;
  summary.moments = moments;
  summary.images = n * moments;
  summary.full_views.assign(n, 0);
  for (const BoardMoment& m : world.moments) {
    summary.shared_moments += m.target_camera < 0;
    summary.moments_seen_by_all +=
        std::all_of(m.full_view.begin(), m.full_view.end(), [](bool b) { return b; });
    for (int c = 0; c < n; ++c) summary.full_views[c] += m.full_view[c];
  }
  std::vector<CameraRays> rays(n);
  for (int c = 0; c < n; ++c) {
    rays[c] = PrecomputeCameraRays(world.rig.cameras[c].camera, options.light,
                                   Mix64(options.world.seed + 31 * c));
  }
  std::vector<Scene> scenes(moments);
  for (int k = 0; k < moments; ++k) scenes[k] = world.SceneAtMoment(k);
  summary.seconds_world = SecondsSince(start);

  const Clock::time_point t = Clock::now();
  const CalibrationBoard board = options.world.Target();
  std::vector<std::vector<int>> visible(moments, std::vector<int>(n, 0));
  std::atomic<std::size_t> bytes{0}, corners_total{0};
  std::atomic<int> partial_views{0};
  ParallelFor(0, static_cast<std::size_t>(moments) * n, [&](std::size_t task) {
    const int k = static_cast<int>(task) / n, c = static_cast<int>(task) % n;
    const RigCamera& cam = world.rig.cameras[c];
    const std::uint64_t image_seed =
        Mix64(options.world.seed * 1000003ULL + 5 * 7919ULL +
              static_cast<std::uint64_t>(c) * 104729ULL + static_cast<std::uint64_t>(k));
    const cv::Mat image =
        RenderImage(scenes[k], rays[c], cam.cam_from_rig, options.render, image_seed);
    const Rigid3d& ref_from_board = world.moments[k].ref_from_board;
    const Eigen::Vector3d normal =
        ref_from_board.RotationMatrix() * board.FrontNormalInBoard();
    std::vector<BoardCornerPx> corners;
    for (int i = 0; i < board.NumCorners(); ++i) {
      Eigen::Vector2d pixel;
      if (IsPointVisible(scenes[k], cam.cam_from_rig, cam.camera, rays[c].valid_radius,
                         ref_from_board * board.CornerInBoard(i), normal, &pixel)) {
        corners.push_back({i, pixel});
      }
    }
    visible[k][c] = static_cast<int>(corners.size());
    if (!corners.empty() && static_cast<int>(corners.size()) < board.NumCorners()) {
      ++partial_views;
    }
    corners_total += corners.size();
    if (!corners.empty()) {
      WriteBoardCornersCsv(folder.TrueCorners(cam.name, k), corners);
    }
    bytes += WritePng(folder.Image(cam.name, k), image, options.png_compression);
    if (options.on_image) options.on_image();
  });
  summary.seconds_render = SecondsSince(t);

  std::vector<BoardVisibilityRow> visibility;
  for (int k = 0; k < moments; ++k) {
    const BoardMoment& m = world.moments[k];
    for (int c = 0; c < n; ++c) {
      visibility.push_back(
          {k, world.rig.cameras[c].name,
           m.target_camera < 0 ? "" : world.rig.cameras[m.target_camera].name,
           visible[k][c], static_cast<bool>(m.full_view[c])});
    }
  }
  WriteBoardVisibilityCsv(folder.Visibility(), visibility);
  summary.board_corners = corners_total;
  summary.partial_views = partial_views;
  summary.bytes_written = bytes;
  summary.seconds_total = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
