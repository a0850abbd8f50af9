// `hoikit demo`: the stages on a freshly simulated session: the caller
// writes the session (`hoikit simulate box`), then calibrate, locate and track run on
// it (run_stage.h) and their results are compared with its ground truth
// (compare_stage.h, track_compare.h).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/run_stage.h"

namespace hoikit {

struct DemoSummary {
  bool simulated = false;   // the session was written; nothing else is set otherwise
  double simulate_s = 0.0;  // wall time of writing the session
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

// Calls `write_session`, which writes the simulated session to `session` and returns
// false when it could not; then runs the stages and the comparison.
DemoSummary DemoSession(const std::filesystem::path& session,
                        const std::function<bool()>& write_session);

}  // namespace hoikit
