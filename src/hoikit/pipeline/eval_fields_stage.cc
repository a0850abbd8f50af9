#include "hoikit/pipeline/eval_fields_stage.h"

#include <fmt/format.h>

#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/fields_file.h"
#include "hoikit/metrics/interaction.h"

namespace hoikit {

void EvalFieldsOptions::Check() const {
  HOIKIT_CHECK_OPTION(EvalFieldsOptions, fps, fps > 0.0);
}

double FieldErrors::MeanDistanceError() const {
  return frames ? error_sum / frames : NAN;
}

std::string EvalFieldsSummary::BriefReport() const {
  std::string text = fmt::format("Eval fields: {} frames at {:.1f} fps", frames, fps);
  const char* separator = "; ";
  for (const auto& [name, r] : fields) {
    text += fmt::format("{}{}: MDE {:.2f} mm, acceleration error {:.2f} m/s^2, {} failed",
                        separator, name, 1e3 * r.MeanDistanceError(),
                        r.accel.count ? r.accel.mean : NAN, r.failed.size());
    separator = ", ";
  }
  return text + ".";
}

EvalFieldsSummary EvaluateFieldFiles(
    const std::filesystem::path& pred_path, const std::filesystem::path& gt_path,
    const EvalFieldsOptions& options,
    const std::function<void(const std::string&, int)>& on_failed_frame) {
  options.Check();
  const std::vector<FieldFrame> gt = ReadFieldsJson(gt_path.string());
  const std::vector<FieldFrame> pred = ReadFieldsJson(pred_path.string());
  const ErrorLocation at_gt(gt_path.string()), at_pred(pred_path.string());
  if (gt.size() != pred.size()) {
    ThrowBadInput("the prediction has " + std::to_string(pred.size()) +
                      " frames but the ground truth has " + std::to_string(gt.size()),
                  at_pred);
  }
  EvalFieldsSummary summary;
  summary.frames = gt.size();
  summary.fps = options.fps;
  for (const auto& [name, field] : gt[0].fields) summary.fields[name];
  for (auto& [name, r] : summary.fields) {
    std::vector<Eigen::Matrix3Xd> g(gt.size()), p(gt.size());
    std::vector<bool> valid(gt.size(), true);
    for (std::size_t i = 0; i < gt.size(); ++i) {
      const std::string where = "frame " + std::to_string(gt[i].frame) + " field " + name;
      const auto git = gt[i].fields.find(name);
      const auto pit = pred[i].fields.find(name);
      if (git == gt[i].fields.end()) ThrowBadInput(where + ": missing", at_gt);
      if (pit == pred[i].fields.end()) ThrowBadInput(where + ": missing", at_pred);
      if (git->second.size() != pit->second.size()) {
        ThrowBadInput(where + ": the prediction has " +
                          std::to_string(pit->second.size()) +
                          " distances but the ground truth has " +
                          std::to_string(git->second.size()),
                      at_pred);
      }
      if (!git->second.allFinite()) ThrowBadInput(where + ": not finite", at_gt);
      // The distances as the x of point sets, for the acceleration error.
      g[i] = Eigen::Matrix3Xd::Zero(3, git->second.size());
      p[i] = g[i];
      g[i].row(0) = git->second.transpose();
      if (!pit->second.allFinite() || pit->second.size() == 0) {
        valid[i] = false;
        r.failed.push_back(gt[i].frame);
        continue;
      }
      p[i].row(0) = pit->second.transpose();
      r.error_sum += FieldError(pit->second, git->second);
      ++r.frames;
    }
    r.accel = AccelError(g, p, valid, options.fps);
    if (on_failed_frame) {
      for (const int f : r.failed) on_failed_frame(name, f);
    }
  }
  return summary;
}

}  // namespace hoikit
