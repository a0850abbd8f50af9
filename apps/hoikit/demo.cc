// hoikit demo: the main job on the embedded default. It simulates the default
// acquisition-box session (as `hoikit simulate box` does), then runs calibrate,
// locate and track on it and compares the results with its ground truth
// (pipeline/demo_stage.h), and writes the session's HTML report, SESSION/report.html
// (report/html_report.h), printing its path.
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/core/progress.h"
#include "hoikit/pipeline/demo_stage.h"
#include "hoikit/report/demo_report.h"
#include "hoikit/report/html_report.h"
#include "hoikit/report/simulate_report.h"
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
  bool json = false;
  app.add_flag("--json", json,
               "Print the comparison with ground truth as JSON on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    std::fprintf(json ? stderr : stdout,
                 "hoikit demo: simulating the default acquisition-box session "
                 "(seed 1, 1920x1080, 4 cameras, 20 steps)\n");
    BoxSessionOptions simulation = PrepareBoxSimulation(args, "hoikit demo");
    Progress progress("rendering", NumBoxSessionImages(args));
    simulation.on_image = [&progress] { progress.Tick(); };
    const DemoSummary summary = DemoSession(args.out, simulation);
    // With --json, stdout holds only the JSON.
    PrintBoxSimulation(args.out, simulation, summary.simulation, json ? stderr : stdout);
    PrintDemoReport(summary, json, stdout);
    // The session's HTML page (docs/report.md); its path on stdout (stderr with --json).
    const HtmlReportOutcome report = WriteSessionReport(args.out, {});
    PrintHtmlReport(report, json ? stderr : stdout, stderr);
    return summary.NumFailed() > 0 || !report.problems.empty() ? 3 : 0;
  });
}

}  // namespace hoikit::cli
