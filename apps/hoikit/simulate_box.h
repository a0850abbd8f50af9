// Shared by `hoikit simulate box` and `hoikit demo`: the box simulation's options as
// the command line gives them, and the run that writes the session and reports it.
#pragma once

#include <cstdint>
#include <string>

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

// Checks and prepares the output folder, writes the session, prints what it wrote and
// the timing report on stdout (progress on stderr). Returns the exit code; throws
// hoikit::Error for the caller's RunGuarded.
int RunBoxSimulation(const BoxSimulationArgs& args, const std::string& command);

}  // namespace hoikit::cli
