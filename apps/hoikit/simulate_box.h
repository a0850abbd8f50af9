// Shared by `hoikit simulate box` and `hoikit demo`: the box simulation's options as
// the command line gives them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "hoikit/pipeline/simulate_box_stage.h"

namespace CLI {
class App;
}

namespace hoikit::cli {

struct BoxSimulationArgs {
  std::string out;
  std::uint64_t seed = 1;
  int width = 1920;
  int height = 1080;
  int steps = 20;
  int calib_views = 24;
  double noise = 2.0;                     // grey levels
  std::string contact_model = "springs";  // sim/grasp_forces.h
  bool force = false;
};

// Adds --seed, --width, --height, --steps, --calib-views, --noise-px,
// --contact-model to `app`.
void AddBoxSimulationOptions(CLI::App& app, BoxSimulationArgs* args);

// Prepares the output folder (refusing a non-empty one without --force) and returns
// the session options the command line gives; `command` is recorded in session.yaml.
// Throws hoikit::Error for the caller's RunGuarded.
BoxSessionOptions PrepareBoxSimulation(const BoxSimulationArgs& args,
                                       const std::string& command);

// How many images the session has (the progress bar's total).
std::size_t NumBoxSessionImages(const BoxSimulationArgs& args);

}  // namespace hoikit::cli
