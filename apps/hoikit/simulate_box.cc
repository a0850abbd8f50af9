// hoikit simulate box: the acquisition box of seed 004 §4 with ground truth.
#include "simulate_box.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "output_folder.h"
#include "hoikit/core/error.h"
#include "hoikit/core/progress.h"
#include "hoikit/report/simulate_report.h"

namespace hoikit::cli {

namespace fs = std::filesystem;

void AddBoxSimulationOptions(CLI::App& app, BoxSimulationArgs* args) {
  app.add_option("--seed", args->seed,
                 "Random seed (integer); the same seed gives byte-identical files")
      ->capture_default_str();
  app.add_option("--width", args->width, "Image width, pixels")
      ->check(Between(64, 8192))
      ->capture_default_str();
  app.add_option("--height", args->height, "Image height, pixels")
      ->check(Between(64, 8192))
      ->capture_default_str();
  app.add_option("--steps", args->steps,
                 "Gripper rotation steps over 360 degrees (20 steps = 18 degrees each)")
      ->check(Between(1, 3600))
      ->capture_default_str();
  app.add_option("--calib-views", args->calib_views,
                 "Chessboard calibration views per camera")
      ->check(Between(1, 1000))
      ->capture_default_str();
  app.add_option("--noise-px", args->noise,
                 "Sensor noise per pixel: standard deviation of additive Gaussian noise, "
                 "in 8-bit grey levels (0-255)")
      ->check(Between(0, 50))
      ->capture_default_str();
  app.add_option("--contact-model", args->contact_model,
                 "How the fingertips share the load (sim/grasp_forces.h): springs "
                 "(compliant fingertips, the thumb held by its spring) or min-norm (the "
                 "minimum-norm share plus the thumb's squeeze)")
      ->check(CLI::IsMember({"springs", "min-norm"}))
      ->capture_default_str();
}

BoxSessionOptions PrepareBoxSimulation(const BoxSimulationArgs& args,
                                       const std::string& command) {
  PrepareOutputFolder(fs::path(args.out), args.force, "session.yaml",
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
  return options;
}

std::size_t NumBoxSessionImages(const BoxSimulationArgs& args) {
  return static_cast<std::size_t>(4) * (args.steps + args.calib_views);
}

void AddSimulateBox(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "box",
      "The acquisition box of the mass-distribution thesis (docs/sim_box.md): four "
      "wide-angle cameras, marker panels, the "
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
      BoxSessionOptions options = PrepareBoxSimulation(
          *args, "hoikit simulate box --seed " + std::to_string(args->seed));
      Progress progress("rendering", NumBoxSessionImages(*args));
      options.on_image = [&progress] { progress.Tick(); };
      const BoxSessionSummary summary = WriteBoxSession(args->out, options);
      PrintBoxSimulation(args->out, options, summary, stdout);
      return 0;
    };
  });
}

}  // namespace hoikit::cli
