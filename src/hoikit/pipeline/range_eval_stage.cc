#include "hoikit/pipeline/range_eval_stage.h"

#include <fmt/format.h>

#include "hoikit/io/ranging/hands_mono_files.h"

namespace hoikit {

void RangeEvalOptions::Check() const { evaluation.Check(); }

std::string RangeEvalSummary::BriefReport() const {
  const RangingEvaluation& e = evaluation;
  std::string text =
      fmt::format("Range eval {}: {} test frames", session.string(), e.test_frames);
  if (e.paper.snn) text += fmt::format(", SNN degree {}", e.paper.snn->degree);
  text += fmt::format(", detector contraction {:.2f} +- {:.2f} px; MRE",
                      e.detector_bias.contraction_px, e.detector_bias.std_error_px);
  const char* separator = " ";
  for (const char* model : {"model1", "model2", "model3", "model4", "hoikit", "limit"}) {
    const ModelErrors* m = e.table.Find(model);
    if (m == nullptr) continue;
    const int all = m->all.frames + m->all.missing;
    text += fmt::format("{}{} {:.2f} % ({} of {} frames)", separator, model,
                        100.0 * m->all.Mre(), m->all.frames, all);
    separator = ", ";
  }
  return text + ".";
}

RangeEvalSummary EvaluateRangingSession(const std::filesystem::path& session,
                                        const RangeEvalOptions& options) {
  options.Check();
  RangeEvalSummary summary;
  summary.session = session;
  summary.evaluation =
      EvaluateRanging(ReadHandsMonoDataset(session), options.evaluation);
  return summary;
}

}  // namespace hoikit
