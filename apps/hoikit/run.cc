// hoikit run SESSION: every stage in order (issue 3: calibrate, then locate; later
// issues append stages). A camera that fails a stage is reported and the stages go on
// with the others; the exit code is then 3.
#include <chrono>
#include <cstdio>

#include "calib_report.h"
#include "commands.h"
#include "common.h"
#include "hoikit/pipeline/track_report.h"
#include "track_print.h"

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
    const auto start = std::chrono::steady_clock::now();
    const CalibrateSummary calibrate = CalibrateSession(session, {});
    const LocateSummary locate = LocateSession(session, {});
    const TrackStageSummary track = RunTrackAfterLocate(session, locate);  // issue 4
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (json) {
      nlohmann::json out;
      out["calibrate"] = CalibrateJson(calibrate);
      out["locate"] = LocateJson(locate);
      if (track.steps_total > 0) out["track"] = TrackSummaryJson(track);  // issue 4
      out["timing_s"] = {
          {"calibrate", calibrate.seconds}, {"locate", locate.seconds}, {"track", track.seconds}, {"total", total}};
      std::printf("%s\n", out.dump(2).c_str());
    } else {
      PrintCalibrate(calibrate, stdout);
      std::printf("\n");
      PrintLocate(locate, stdout);
      if (track.steps_total > 0) {  // issue 4
        std::printf("\n");
        PrintTrack(track, stdout);
      }
      std::printf("\nrun: %.2f s\n", total);
    }
    return calibrate.NumFailed() + locate.NumFailed() > 0 ? 3 : 0;
  });
}

}  // namespace hoikit::cli
