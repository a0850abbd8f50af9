// The range eval stage (`hoikit range eval DIR`): every ranging model (seed 000's
// model1-4 and hoikit's palm PnP) and the physical limit (Cramér-Rao bound of the palm
// pose) against the ground truth of a hands-mono session (written by `hoikit simulate
// hands-mono`, read by io/ranging/hands_mono_files.h): MRE (seed 000 Eq. 25)
// per distance and condition in the layout of Tables 2-4
// (ranging/session_evaluation.h).
#pragma once

#include <filesystem>
#include <string>

#include "hoikit/ranging/session_evaluation.h"

namespace hoikit {

struct RangeEvalOptions {
  RangingEvaluationOptions evaluation;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct RangeEvalSummary {
  std::filesystem::path session;
  RangingEvaluation evaluation;

  // One paragraph: test frames, the SNN's degree, the detector bias, and the overall MRE
  // and coverage of every model and the limit.
  std::string BriefReport() const;
};

// Throws hoikit::Error (kBadInput) naming the file and line of a malformed session file.
RangeEvalSummary EvaluateRangingSession(const std::filesystem::path& session,
                                        const RangeEvalOptions& options = {});

}  // namespace hoikit
