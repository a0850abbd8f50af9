#include "hoikit/pipeline/simulate_hands_mono_stage.h"

namespace hoikit {

void HandsMonoSessionOptions::Check() const { world.Check(); }

HandsMonoSessionSummary WriteHandsMonoSession(const std::filesystem::path& dir,
                                              const HandsMonoSessionOptions& options) {
  options.Check();
  const HandsMonoSession session = SimulateHandsMono(options.world);
  WriteHandsMonoFiles(dir, session);
  HandsMonoSessionSummary summary;
  summary.test_frames = session.test.size();
  summary.fit_frames = session.fit.size();
  summary.subjects = session.subjects.size();
  return summary;
}

}  // namespace hoikit
