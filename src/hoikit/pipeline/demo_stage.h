// `hoikit demo`: the stages on a freshly simulated session: the session is written
// as `hoikit simulate box` writes it (simulate_box_stage.h), then calibrate, locate and
// track run on it (run_stage.h) and their results are compared with its ground truth
// (compare_stage.h, track_compare.h).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/run_stage.h"
#include "hoikit/pipeline/simulate_box_stage.h"

namespace hoikit {

struct DemoSummary {
  BoxSessionSummary simulation;  // what was written; seconds_total is its wall time
  RunSummary stages;        // calibrate, locate, track
  CompareSummary compare;   // every camera and the tracking against the truth
  double compare_s = 0.0;

  // Wall seconds by stage: "simulate", "calibrate", "locate", "track", "compare".
  std::map<std::string, double> Timing() const;
  // Cameras that failed calibrate or locate (the demo's exit status).
  int NumFailed() const;
  // One paragraph: the stages' brief reports and the comparison's.
  std::string BriefReport() const;
};

// Writes the simulated session to `session` (WriteBoxSession: the folder must have been
// prepared; throws Error(kIo) when it cannot be written), then runs the stages and the
// comparison.
DemoSummary DemoSession(const std::filesystem::path& session,
                        const BoxSessionOptions& simulation);

}  // namespace hoikit
