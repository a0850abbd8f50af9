// hoikit run SESSION: every stage in order (calibrate, locate, track;
// pipeline/run_stage.h). A camera that fails a stage, or a step where the track finds
// no object pose, is reported and the stages go on with the rest; the exit code is
// then 3.
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/run_stage.h"
#include "hoikit/report/run_report.h"

namespace hoikit::cli {

int RunRun(int argc, char** argv) {
  CLI::App app("Run every stage on a session (calibrate, locate, track)", "hoikit run");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session;
  bool json = false;
  app.add_option("session", session, "Session folder")->required();
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const RunSummary summary = RunSession(session, {});
    PrintRunReport(summary, json, stdout);
    return summary.NumFailed() > 0 ? 3 : 0;
  });
}

}  // namespace hoikit::cli
