#include "hoikit/pipeline/eval_object_stage.h"

#include <fmt/format.h>

#include <numbers>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/bop_dataset.h"
#include "hoikit/io/benchmarks/bop_files.h"

namespace hoikit {

void EvalObjectOptions::Check() const {
  HOIKIT_CHECK_OPTION(EvalObjectOptions, scene_id.value_or(0), scene_id.value_or(0) >= 0);
}

std::string EvalObjectSummary::BriefReport() const {
  const ObjectMetrics& m = eval.all;
  return fmt::format(
      "Eval object: {} instances of {} objects, {} without a finite estimate; ADD-S AUC "
      "{:.2f} %, ADD AUC {:.2f} %, ADD-S < 2 cm {:.2f} %, ADD < 2 cm {:.2f} %, "
      "ADD(-S)-0.1D {:.2f} %; mean errors {:.2f} deg, {:.2f} mm; {} failures.",
      m.instances, eval.per_object.size(), m.missing, 100 * m.adds_auc, 100 * m.add_auc,
      100 * m.adds_below_2cm, 100 * m.add_below_2cm, 100 * m.add_or_adds_01d,
      m.mean_rotation_error * 180.0 / std::numbers::pi, m.mean_translation_error * 1e3,
      eval.failures.size());
}

EvalObjectSummary EvaluateObjectFiles(const EvalObjectPaths& paths,
                                      const EvalObjectOptions& options) {
  options.Check();
  const bool mm = options.millimetres;
  const std::vector<PoseRecord> gt =
      ReadBopGroundTruth(paths.gt, options.scene_id.value_or(-1), mm);
  const std::vector<PoseRecord> est = ReadBopResultsCsv(paths.pred.string(), mm);
  if (est.empty()) ThrowBadInput("no estimates", ErrorLocation(paths.pred.string()));
  std::set<int> needed;
  for (const PoseRecord& r : gt) needed.insert(r.object_id);
  std::map<int, ObjectModel> models = ReadBopModels(paths.models, mm, needed);
  if (options.symmetric) {
    for (auto& [id, model] : models) model.symmetric = options.symmetric->count(id) > 0;
  }
  for (const int id : needed) {
    if (!models.count(id)) {
      ThrowBadInput("no model obj_" + std::to_string(id) + ".ply for object " +
                        std::to_string(id) + " of the ground truth",
                    ErrorLocation(paths.models.string()));
    }
  }
  EvalObjectSummary summary;
  summary.eval = EvaluateObjects(gt, est, models);
  return summary;
}

}  // namespace hoikit
