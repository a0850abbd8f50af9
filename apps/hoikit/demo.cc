// hoikit demo: the main job on the embedded default. It simulates the default
// acquisition-box session (as `hoikit simulate box` does), then runs calibrate,
// locate and track on it and compares the results with its ground truth
// (pipeline/demo_stage.h).
#include <unistd.h>

#include <cstdio>

#include "commands.h"
#include "common.h"
#include "hoikit/pipeline/demo_stage.h"
#include "hoikit/report/demo_report.h"
#include "simulate_box.h"

namespace hoikit::cli {
namespace {

// Runs `print` with its stdout sent to stderr, so that stdout holds only the JSON.
int WithStdoutOnStderr(const std::function<int()>& print) {
  std::fflush(stdout);
  const int saved_stdout = dup(STDOUT_FILENO);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  const int code = print();
  std::fflush(stdout);
  dup2(saved_stdout, STDOUT_FILENO);
  close(saved_stdout);
  return code;
}

}  // namespace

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
  bool json = false;
  app.add_flag("--json", json,
               "Print the comparison with ground truth as JSON on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    std::fprintf(json ? stderr : stdout,
                 "hoikit demo: simulating the default acquisition-box session "
                 "(seed 1, 1920x1080, 4 cameras, 20 steps)\n");
    int simulated = 0;
    const DemoSummary summary = DemoSession(args.out, [&] {
      const auto simulate = [&] { return RunBoxSimulation(args, "hoikit demo"); };
      simulated = json ? WithStdoutOnStderr(simulate) : simulate();
      return simulated == 0;
    });
    if (!summary.simulated) return simulated;
    PrintDemoReport(summary, json, stdout);
    return summary.NumFailed() > 0 ? 3 : 0;
  });
}

}  // namespace hoikit::cli
