#include "hoikit/pipeline/run_stage.h"

#include <fmt/format.h>

#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

void RunOptions::Check() const {
  calibrate.Check();
  locate.Check();
  track.Check();
}

int RunSummary::NumFailed() const {
  return calibrate.NumFailed() + locate.NumFailed() +
         (Tracked() ? track.NumStepsWithoutObjectPose() : 0);
}

std::string RunSummary::BriefReport() const {
  std::string report = calibrate.BriefReport() + " " + locate.BriefReport() + " ";
  report += Tracked() ? track.BriefReport()
                      : std::string("Track: not run (locate wrote no rig).");
  return report + fmt::format(" Run: {:.2f} s.", seconds);
}

RunSummary RunSession(const std::filesystem::path& session, const RunOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  RunSummary summary;
  summary.calibrate = CalibrateSession(session, options.calibrate);
  summary.locate = LocateSession(session, options.locate);
  if (!summary.locate.output.empty())
    summary.track = TrackSession(session, options.track);
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
