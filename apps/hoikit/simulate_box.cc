// hoikit simulate box: the acquisition box of seed 004 §4 with ground truth.
#include "simulate_box.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/core/progress.h"
#include "hoikit/pipeline/simulate_box_stage.h"
#include "output_folder.h"

namespace hoikit::cli {
namespace {

namespace fs = std::filesystem;

}  // namespace

void AddBoxSimulationOptions(CLI::App& app, BoxSimulationArgs* args) {
  app.add_option("--seed", args->seed,
                 "Random seed (integer); the same seed gives byte-identical files")
      ->capture_default_str();
  app.add_option("--width", args->width, "Image width, pixels")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  app.add_option("--height", args->height, "Image height, pixels")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  app.add_option("--steps", args->steps,
                 "Gripper rotation steps over 360 degrees (20 steps = 18 degrees each)")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  app.add_option("--calib-views", args->calib_views,
                 "Chessboard calibration views per camera")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--noise-px", args->noise,
                 "Sensor noise per pixel: standard deviation of additive Gaussian noise, "
                 "in 8-bit grey levels (0-255)")
      ->check(CLI::Range(0.0, 50.0))
      ->capture_default_str();
  app.add_option("--contact-model", args->contact_model,
                 "How the fingertips share the load (sim/grasp_forces.h): springs "
                 "(compliant fingertips, the thumb held by its spring) or min-norm (the "
                 "minimum-norm share plus the thumb's squeeze)")
      ->check(CLI::IsMember({"springs", "min-norm"}))
      ->capture_default_str();
}

int RunBoxSimulation(const BoxSimulationArgs& args, const std::string& command) {
  const fs::path out(args.out);
  PrepareOutputFolder(
      out, args.force, "session.yaml",
      {"session.yaml", "markers", "calib", "capture", "ground_truth", "results"});

  BoxSessionOptions options;
  options.world.seed = args.seed;
  options.world.steps = args.steps;
  options.world.lens.width = args.width;
  options.world.lens.height = args.height;
  options.calib.views = args.calib_views;
  options.render.noise_sigma = args.noise;
  options.world.forces.model = *ContactModelFromName(args.contact_model);
  options.source = command;
  const std::size_t total = static_cast<std::size_t>(4) * (args.steps + args.calib_views);
  Progress progress("rendering", total);
  options.on_image = [&progress] { progress.Tick(); };
  const BoxSessionSummary s = WriteBoxSession(out, options);

  const double pixels = static_cast<double>(s.images) * args.width * args.height;
  std::printf("wrote %s\n", out.string().c_str());
  std::printf("  cameras       %d (left, right, top, front), %dx%d, wide-angle lens\n",
              s.cameras, args.width, args.height);
  std::printf(
      "  calibration   %d images (%d chessboard views per camera, board %s), "
      "%zu board corners\n",
      s.cameras * s.calib_views, s.calib_views, options.calib.board.ToString().c_str(),
      s.board_corners);
  std::printf(
      "  capture       %d images (%d steps x %.1f deg), %zu visible marker "
      "corners\n",
      s.cameras * s.steps, s.steps, 360.0 / s.steps, s.marker_corners);
  std::printf(
      "  forces        capture/forces.csv (4 fingertips x %d steps; smallest "
      "true force %.2f N)\n",
      s.steps, s.min_normal_force_n);
  std::printf(
      "  ground truth  ground_truth/ (intrinsics, rig, object and fingertip "
      "poses, mass properties, contact forces, corners of every image)\n");
  std::printf("  images        %d PNG, %.1f MB, %.1f %% of pixels supersampled\n",
              s.images, s.bytes_written / 1e6, 100.0 * s.pixels_supersampled / pixels);
  std::printf(
      "timing (wall s): world %.2f, camera rays %.2f, calibration %.2f, "
      "capture %.2f, total %.2f\n",
      s.seconds_world, s.seconds_rays, s.seconds_calib, s.seconds_capture,
      s.seconds_total);
  return 0;
}

void AddSimulateBox(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "box",
      "The acquisition box of seed 004 §4: four wide-angle cameras, marker panels, the "
      "modular object in the hand-shaped gripper, chessboard views, forces, and the "
      "exact ground truth");
  auto args = std::make_shared<BoxSimulationArgs>();
  sub->add_option("--out", args->out, "Output session folder (created; must be empty)")
      ->required();
  AddBoxSimulationOptions(*sub, args.get());
  sub->add_flag("--force", args->force,
                "Write into a non-empty folder, replacing an earlier session there");
  sub->callback([action, args] {
    *action = [args] {
      return RunBoxSimulation(*args,
                              "hoikit simulate box --seed " + std::to_string(args->seed));
    };
  });
}

}  // namespace hoikit::cli
