// hoikit simulate board-rig: a shared-board calibration sequence of a multi-camera rig
// with ground truth, as plain image folders for `hoikit calibrate --images`.
#include <filesystem>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "output_folder.h"
#include "hoikit/core/error.h"
#include "hoikit/core/progress.h"
#include "hoikit/markers/calibration_board.h"
#include "hoikit/report/simulate_report.h"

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
  std::string board;  // empty: the default chessboard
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
  if (!args.board.empty()) options.world.target = CalibrationBoard::Parse(args.board);
  options.source = "hoikit simulate board-rig --seed " + std::to_string(args.seed) +
                   " --cameras " + std::to_string(args.cameras) + " --width " +
                   std::to_string(args.width) + " --height " +
                   std::to_string(args.height) + " --views " + std::to_string(args.views) +
                   (args.board.empty() ? "" : " --board " + args.board);
  Progress progress("rendering", static_cast<std::size_t>(args.cameras) * args.views);
  options.on_image = [&progress] { progress.Tick(); };
  const BoardRigSessionSummary s = WriteBoardRigSession(out, options);

  PrintBoardRigSimulation(out, options, s, stdout);
  return 0;
}

}  // namespace

void AddSimulateBoardRig(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "board-rig",
      "A multi-camera rig and a board (chessboard, ChArUco, AprilGrid) moved through its "
      "working volume, every "
      "camera capturing every moment (images/<camera>/NNN.png), with the true "
      "intrinsics and cam_from_ref");
  auto args = std::make_shared<BoardRigArgs>();
  sub->add_option("--out", args->out, "Output folder (created; must be empty)")
      ->required();
  sub->add_option("--seed", args->seed,
                  "Random seed (integer); the same seed gives byte-identical files")
      ->capture_default_str();
  sub->add_option("--cameras", args->cameras, "Number of cameras on the arc")
      ->check(Between(2, 8))
      ->capture_default_str();
  sub->add_option("--width", args->width, "Image width, pixels")
      ->check(Between(64, 8192))
      ->capture_default_str();
  sub->add_option("--height", args->height, "Image height, pixels")
      ->check(Between(64, 8192))
      ->capture_default_str();
  sub->add_option("--views", args->views,
                  "Board positions (moments), i.e. images per camera; one in three in "
                  "the shared volume")
      ->check(Between(3, 1000))
      ->capture_default_str();
  sub->add_option("--noise-px", args->noise,
                  "Sensor noise per pixel: standard deviation of additive Gaussian "
                  "noise, in 8-bit grey levels (0-255)")
      ->check(Between(0, 50))
      ->capture_default_str();
  sub->add_option("--board", args->board,
                  "The board moved: chessboard:COLSxROWS:SQUARE_M (default "
                  "chessboard:9x6:0.03), charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT[:legacy] "
                  "or aprilgrid:COLSxROWS:TAG_M:SPACING (metres); the moments are placed "
                  "for the chessboard covering it, and views that cut it show it in part");
  sub->add_flag("--force", args->force,
                "Write into a non-empty folder, replacing an earlier sequence there");
  sub->callback([action, args] { *action = [args] { return Run(*args); }; });
}

}  // namespace hoikit::cli
