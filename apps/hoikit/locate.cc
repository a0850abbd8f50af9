// hoikit locate SESSION: camera poses in the box frame from its ArUco markers
// (issue 3 §2); writes results/rig.yaml.
#include <cstdio>

#include "calib_report.h"
#include "commands.h"
#include "common.h"

namespace hoikit::cli {

int RunLocate(int argc, char** argv) {
  CLI::App app("Locate every camera in the box frame from the box's markers",
               "hoikit locate");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session;
  bool json = false;
  app.add_option("session", session, "Session folder (after hoikit calibrate)")
      ->required();
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const LocateSummary summary = LocateSession(session, {});
    if (json) {
      std::printf("%s\n", LocateJson(summary).dump(2).c_str());
    } else {
      PrintLocate(summary, stdout);
    }
    for (const CameraLocateResult& c : summary.cameras) {
      if (!c.ok)
        std::fprintf(stderr, "hoikit locate: camera %s: %s\n", c.name.c_str(),
                     c.failure.c_str());
    }
    return summary.NumFailed() > 0 ? 3 : 0;
  });
}

}  // namespace hoikit::cli
