// hoikit simulate board-rig: a shared-board calibration sequence of a multi-camera rig
// with ground truth, as plain image folders for `hoikit calibrate --images`.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.h"
#include "common.h"
#include "output_folder.h"
#include "hoikit/core/error.h"
#include "hoikit/core/progress.h"
#include "hoikit/pipeline/simulate_board_rig_stage.h"

namespace hoikit::cli {
namespace {

namespace fs = std::filesystem;

struct BoardRigArgs {
  std::string out;
  std::uint64_t seed = 1;
  int cameras = 4;
  int width = 1920;
  int height = 1080;
  int views = 48;
  double noise = 2.0;
  bool force = false;
};


int Run(const BoardRigArgs& args) {
  const fs::path out(args.out);
  PrepareOutputFolder(out, args.force, "board_rig.yaml",
                      {"board_rig.yaml", "images", "ground_truth", "results"});
  BoardRigSessionOptions options;
  options.world.seed = args.seed;
  options.world.cameras = args.cameras;
  options.world.moments = args.views;
  options.world.lens.width = args.width;
  options.world.lens.height = args.height;
  options.render.noise_sigma = args.noise;
  options.source = "hoikit simulate board-rig --seed " + std::to_string(args.seed) +
                   " --cameras " + std::to_string(args.cameras) + " --width " +
                   std::to_string(args.width) + " --height " +
                   std::to_string(args.height) + " --views " + std::to_string(args.views);
  Progress progress("rendering", static_cast<std::size_t>(args.cameras) * args.views);
  options.on_image = [&progress] { progress.Tick(); };
  const BoardRigSessionSummary s = WriteBoardRigSession(out, options);

  std::printf("wrote %s\n", out.string().c_str());
  std::printf("  cameras       %d (cam0 = reference), %dx%d, mixed lenses on an arc\n",
              s.cameras, args.width, args.height);
  std::printf(
      "  moments       %d (%d in the shared volume, %d pushed to one camera's image "
      "edges); board %s\n",
      s.moments, s.shared_moments, s.moments - s.shared_moments,
      options.world.board.board.ToString().c_str());
  std::printf("  whole board   in every camera at %d moments; per camera:",
              s.moments_seen_by_all);
  for (int c = 0; c < s.cameras; ++c) std::printf(" cam%d %d", c, s.full_views[c]);
  std::printf("\n");
  std::printf(
      "  images        %d PNG under images/<camera>/, %.1f MB, %zu visible corners\n",
      s.images, s.bytes_written / 1e6, s.board_corners);
  std::printf(
      "  ground truth  ground_truth/ (rig.yaml with cam_from_ref, intrinsics, board "
      "poses, corners of every image, visibility.csv)\n");
  std::printf("  calibrate     hoikit calibrate");
  for (int c = 0; c < s.cameras; ++c) {
    std::printf(" --images cam%d=%s/images/cam%d", c, out.string().c_str(), c);
  }
  std::printf(" --board %s --out %s/results/rig.yaml\n",
              options.world.board.board.ToString().c_str(), out.string().c_str());
  std::printf(
      "  compare       hoikit compare --rig %s/results/rig.yaml --truth "
      "%s/ground_truth/rig.yaml\n",
      out.string().c_str(), out.string().c_str());
  std::printf("timing (wall s): world %.2f, render %.2f, total %.2f\n", s.seconds_world,
              s.seconds_render, s.seconds_total);
  return 0;
}

}  // namespace

void AddSimulateBoardRig(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "board-rig",
      "A multi-camera rig and a chessboard moved through its working volume, every "
      "camera capturing every moment (images/<camera>/NNN.png), with the true "
      "intrinsics and cam_from_ref");
  auto args = std::make_shared<BoardRigArgs>();
  sub->add_option("--out", args->out, "Output folder (created; must be empty)")
      ->required();
  sub->add_option("--seed", args->seed,
                  "Random seed (integer); the same seed gives byte-identical files")
      ->capture_default_str();
  sub->add_option("--cameras", args->cameras, "Number of cameras on the arc")
      ->check(CLI::Range(2, 8))
      ->capture_default_str();
  sub->add_option("--width", args->width, "Image width, pixels")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  sub->add_option("--height", args->height, "Image height, pixels")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  sub->add_option("--views", args->views,
                  "Board positions (moments), i.e. images per camera; one in three in "
                  "the shared volume")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  sub->add_option("--noise-px", args->noise,
                  "Sensor noise per pixel: standard deviation of additive Gaussian "
                  "noise, in 8-bit grey levels (0-255)")
      ->check(CLI::Range(0.0, 50.0))
      ->capture_default_str();
  sub->add_flag("--force", args->force,
                "Write into a non-empty folder, replacing an earlier sequence there");
  sub->callback([action, args] { *action = [args] { return Run(*args); }; });
}

}  // namespace hoikit::cli
