// hoikit demo: the main job on the embedded default. It simulates the default
// acquisition-box session and prints what it produced (later stages extend it).
#include <cstdio>

#include "calib_demo.h"
#include "commands.h"
#include "common.h"
#include "simulate_box.h"

namespace hoikit::cli {

int RunDemo(int argc, char** argv) {
  CLI::App app(
      "Simulate the default acquisition-box session and show what hoikit does "
      "with it",
      "hoikit demo");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  BoxSimulationArgs args;
  args.out = "demo_session";
  app.add_option("--out", args.out, "Session folder to write")->capture_default_str();
  app.add_flag("--force", args.force,
               "Write into a non-empty folder, replacing an earlier session there");
  bool json = false;  // issue 3: calibrate, locate, compare after simulating
  app.add_flag("--json", json,
               "Print the comparison with ground truth as JSON on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    std::fprintf(json ? stderr : stdout,
                 "hoikit demo: simulating the default acquisition-box session "
                 "(seed 1, 1920x1080, 4 cameras, 20 steps)\n");
    return RunDemoStages([&] { return RunBoxSimulation(args, "hoikit demo"); }, args.out,
                         json);  // issue 3
  });
}

}  // namespace hoikit::cli
