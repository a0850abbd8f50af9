// hoikit report SESSION [--out FILE.html]: one self-contained HTML page of a session's
// calibration, camera poses, tracking, forces, multi-view hands, ranging and 3D scene, with the ground truth
// where the session has it (report/html_report.h, docs/report.md).
#include <cstdio>
#include <string>

#include "command.h"
#include "common.h"
#include "hoikit/report/html_report.h"

namespace hoikit::cli {

int RunReport(int argc, char** argv) {
  CLI::App app(
      "Write one self-contained HTML page of a session: tables, figures, accuracy "
      "against the ground truth and a 3D scene (docs/report.md)",
      "hoikit report");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session, out;
  app.add_option("session", session, "The session folder (hoikit simulate box, acquire, simulate hands-multiview, "
                 "simulate hands-mono)")
      ->required();
  app.add_option("--out", out,
                 "The HTML file to write (default: SESSION/report.html)");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const HtmlReportOutcome outcome = WriteSessionReport(session, out);
    PrintHtmlReport(outcome, stdout, stderr);
    // The page is written either way; an unreadable file is bad input, or an I/O
    // failure when the system refused it (permission denied).
    if (outcome.problems.empty()) return 0;
    return outcome.io_problem ? 4 : 3;
  });
}

}  // namespace hoikit::cli
