#include "hoikit/pipeline/demo_stage.h"

#include <fmt/format.h>

#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

std::map<std::string, double> DemoSummary::Timing() const {
  return {{"simulate", simulation.seconds_total},
          {"calibrate", stages.calibrate.seconds},
          {"locate", stages.locate.seconds},
          {"track", stages.track.seconds},
          {"compare", compare_s}};
}

int DemoSummary::NumFailed() const {
  return stages.calibrate.NumFailed() + stages.locate.NumFailed();
}

std::string DemoSummary::BriefReport() const {
  return fmt::format("Demo: simulated in {:.2f} s. ", simulation.seconds_total) + stages.BriefReport() +
         " " + compare.BriefReport();
}

DemoSummary DemoSession(const std::filesystem::path& session,
                        const BoxSessionOptions& simulation) {
  DemoSummary summary;
  summary.simulation = WriteBoxSession(session, simulation);
  summary.stages = RunSession(session, {});
  const auto start = std::chrono::steady_clock::now();
  summary.compare = CompareSession(session);
  summary.compare_s = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
