#include "hoikit/pipeline/demo_stage.h"

#include <fmt/format.h>

#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

std::map<std::string, double> DemoSummary::Timing() const {
  return {{"simulate", simulate_s},
          {"calibrate", stages.calibrate.seconds},
          {"locate", stages.locate.seconds},
          {"track", stages.track.seconds},
          {"compare", compare_s}};
}

int DemoSummary::NumFailed() const {
  return stages.calibrate.NumFailed() + stages.locate.NumFailed();
}

std::string DemoSummary::BriefReport() const {
  if (!simulated) return "Demo: the session could not be simulated.";
  return fmt::format("Demo: simulated in {:.2f} s. ", simulate_s) + stages.BriefReport() +
         " " + compare.BriefReport();
}

DemoSummary DemoSession(const std::filesystem::path& session,
                        const std::function<bool()>& write_session) {
  DemoSummary summary;
  auto start = std::chrono::steady_clock::now();
  summary.simulated = write_session();
  if (!summary.simulated) return summary;
  summary.simulate_s = SecondsSince(start);
  summary.stages = RunSession(session, {});
  start = std::chrono::steady_clock::now();
  summary.compare = CompareSession(session);
  summary.compare_s = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
