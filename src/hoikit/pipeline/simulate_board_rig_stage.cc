#include "hoikit/pipeline/simulate_board_rig_stage.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <string_view>
#include <vector>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/check.h"
#include "hoikit/core/parallel.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/io/base/png_file.h"
#include "hoikit/core/random.h"
#include "hoikit/sim/visible_corners.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

void WriteDescription(const fs::path& root, const BoardRigWorld& world,
                      const std::string& source) {
  const BoardRigWorldOptions& o = world.options;
  YamlWriter w(root / "board_rig.yaml");
  w.Comment(
      " Synthetic shared-board rig calibration sequence (hoikit simulate board-rig).");
  w.Comment(
      " images/<camera>/NNN.png: moment NNN seen by every camera (same file name).");
  w.Comment(
      " ground_truth/rig.yaml: intrinsics and cam_from_ref (metres; ref = first "
      "camera).");
  w.String("description",
           "Cameras on an arc converging on a working volume, a chessboard moved through "
           "it; greyscale 8-bit PNG images, docs/sim_board_rig.md");
  w.String("source", source);
  // As text: FileStorage integers are 32-bit, seeds are 64-bit.
  w.String("seed", std::to_string(o.seed));
  w.String("board", o.board.board.ToString());
  w.Double("board_margin_m", o.board.board_margin_m);
  w.fs() << "camera_names"
         << "[";
  for (const std::string& name : world.rig.Names()) w.fs() << name;
  w.fs() << "]";
  w.fs() << "image_width" << o.lens.width;
  w.fs() << "image_height" << o.lens.height;
  w.fs() << "moments" << o.moments;
  std::string command = "hoikit calibrate";
  for (const std::string& name : world.rig.Names()) {
    command += " --images " + name + "=DIR/images/" + name;
  }
  command += " --board " + o.board.board.ToString() + " --out DIR/results/rig.yaml";
  w.String("calibrate_command", command);
  w.String("compare_command",
           "hoikit compare --rig DIR/results/rig.yaml --truth DIR/ground_truth/rig.yaml");
  w.Commit();
}

void WriteGroundTruth(const fs::path& root, const BoardRigWorld& world) {
  const fs::path truth = root / "ground_truth";
  RigFile rig;
  rig.rig = world.rig;
  rig.frame = "ref";
  WriteRigYaml(truth / "rig.yaml", rig);
  for (const RigCamera& cam : world.rig.cameras) {
    WriteIntrinsicsYaml(truth / "intrinsics" / (cam.name + ".yaml"), cam.camera);
  }
  PoseSequence poses;
  poses.transform = "ref_from_board";
  poses.num_steps = static_cast<int>(world.moments.size());
  for (std::size_t k = 0; k < world.moments.size(); ++k) {
    poses.Set(static_cast<int>(k), world.moments[k].ref_from_board);
  }
  WritePosesYaml(truth / "board_poses.yaml", poses);
}

}  // namespace

void BoardRigSessionOptions::Check() const {
  world.Check();
  render.Check();
  HOIKIT_CHECK_OPTION(BoardRigSessionOptions, png_compression,
                      png_compression >= 0 && png_compression <= 9);
}

fs::path BoardRigImage(const fs::path& root, const std::string& camera, int moment) {
  return root / "images" / camera / (IndexName(moment) + ".png");
}

BoardRigSessionSummary WriteBoardRigSession(const fs::path& root,
                                            const BoardRigSessionOptions& options) {
  options.Check();
  const Clock::time_point start = Clock::now();
  const BoardRigWorld world = MakeBoardRigWorld(options.world);
  const int n = static_cast<int>(world.rig.cameras.size());
  const int moments = static_cast<int>(world.moments.size());
  WriteDescription(root, world, options.source);
  WriteGroundTruth(root, world);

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
  summary.seconds_world = Seconds(start);

  const Clock::time_point t = Clock::now();
  const Chessboard& board = options.world.board.board;
  std::vector<std::vector<int>> visible(moments, std::vector<int>(n, 0));
  std::atomic<std::size_t> bytes{0}, corners_total{0};
  ParallelFor(0, static_cast<std::size_t>(moments) * n, [&](std::size_t task) {
    const int k = static_cast<int>(task) / n, c = static_cast<int>(task) % n;
    const RigCamera& cam = world.rig.cameras[c];
    const std::uint64_t image_seed =
        Mix64(options.world.seed * 1000003ULL + 5 * 7919ULL +
              static_cast<std::uint64_t>(c) * 104729ULL + static_cast<std::uint64_t>(k));
    const cv::Mat image =
        RenderImage(scenes[k], rays[c], cam.cam_from_rig, options.render, image_seed);
    const Rigid3d& ref_from_board = world.moments[k].ref_from_board;
    const Eigen::Vector3d normal = -ref_from_board.RotationMatrix().col(2);
    std::vector<BoardCornerPx> corners;
    for (int i = 0; i < board.NumCorners(); ++i) {
      Eigen::Vector2d pixel;
      if (IsPointVisible(scenes[k], cam.cam_from_rig, cam.camera, rays[c].valid_radius,
                         ref_from_board * board.CornerInBoard(i), normal, &pixel)) {
        corners.push_back({i, pixel});
      }
    }
    visible[k][c] = static_cast<int>(corners.size());
    corners_total += corners.size();
    if (!corners.empty()) {
      WriteBoardCornersCsv(
          root / "ground_truth" / "calib" / cam.name / (IndexName(k) + ".csv"), corners);
    }
    bytes += WritePng(BoardRigImage(root, cam.name, k), image, options.png_compression);
    if (options.on_image) options.on_image();
  });
  summary.seconds_render = Seconds(t);

  CsvWriter csv({"moment", "camera", "target", "corners_visible", "full_view"});
  csv.AddComment(
      "Per moment and camera: the camera a coverage moment was placed for (empty for a "
      "shared moment),");
  csv.AddComment(
      "the board corners visible in the image, and 1 when the whole board is in view.");
  for (int k = 0; k < moments; ++k) {
    const BoardMoment& m = world.moments[k];
    for (int c = 0; c < n; ++c) {
      csv.AddRow({IndexName(k), world.rig.cameras[c].name,
                  m.target_camera < 0 ? "" : world.rig.cameras[m.target_camera].name,
                  std::to_string(visible[k][c]), m.full_view[c] ? "1" : "0"});
    }
  }
  WriteFileAtomic(root / "ground_truth" / "visibility.csv", csv.str());
  summary.board_corners = corners_total;
  summary.bytes_written = bytes;
  summary.seconds_total = Seconds(start);
  return summary;
}

}  // namespace hoikit
