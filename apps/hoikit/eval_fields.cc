// hoikit eval fields: interaction-field errors (seed 003 §A, ARCTIC's metrics): mean
// distance error per field and its acceleration error.
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "eval_format.h"
#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/fields_file.h"
#include "hoikit/metrics/accel_error.h"
#include "hoikit/metrics/interaction.h"

namespace hoikit::cli {
namespace {

struct FieldsArgs {
  std::string pred, gt;
  double fps = 30.0;
  bool json = false;
};

struct FieldResult {
  double error_sum = 0.0;
  int frames = 0;
  std::vector<int> failed;
  AccelErrorSummary accel;
};

int Run(const FieldsArgs& a) {
  const std::vector<FieldFrame> gt = ReadFieldsJson(a.gt);
  const std::vector<FieldFrame> pred = ReadFieldsJson(a.pred);
  if (gt.size() != pred.size()) {
    ThrowBadInput("the prediction has " + std::to_string(pred.size()) +
                      " frames but the ground truth has " + std::to_string(gt.size()),
                  ErrorLocation(a.pred));
  }
  std::map<std::string, FieldResult> results;
  for (const auto& [name, field] : gt[0].fields) results[name];
  for (auto& [name, r] : results) {
    std::vector<Eigen::Matrix3Xd> g(gt.size()), p(gt.size());
    std::vector<bool> valid(gt.size(), true);
    for (std::size_t i = 0; i < gt.size(); ++i) {
      const std::string where = "frame " + std::to_string(gt[i].frame) + " field " + name;
      const auto git = gt[i].fields.find(name);
      const auto pit = pred[i].fields.find(name);
      if (git == gt[i].fields.end())
        ThrowBadInput(where + ": missing", ErrorLocation(a.gt));
      if (pit == pred[i].fields.end())
        ThrowBadInput(where + ": missing", ErrorLocation(a.pred));
      if (git->second.size() != pit->second.size()) {
        ThrowBadInput(where + ": the prediction has " +
                          std::to_string(pit->second.size()) +
                          " distances but the ground truth has " +
                          std::to_string(git->second.size()),
                      ErrorLocation(a.pred));
      }
      if (!git->second.allFinite())
        ThrowBadInput(where + ": not finite", ErrorLocation(a.gt));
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
    r.accel = AccelError(g, p, valid, a.fps);
    for (const int f : r.failed) {
      std::fprintf(
          stderr,
          "hoikit eval fields: frame %d field %s: non-finite, counted as failed\n", f,
          name.c_str());
    }
  }
  if (a.json) {
    nlohmann::json j;
    j["frames"] = gt.size();
    j["fps"] = a.fps;
    for (const auto& [name, r] : results) {
      j["fields"][name] = {
          {"mean_distance_error_mm", r.frames ? r.error_sum / r.frames * 1e3 : 0.0},
          {"accel_error_m_per_s2", r.accel.mean},
          {"evaluated_frames", r.frames},
          {"failed_frames", r.failed}};
    }
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("hoikit eval fields: %zu frames, acceleration at %s fps (ARCTIC)\n\n",
              gt.size(), Fixed(a.fps, 1).c_str());
  PrintRow("field", "MDE (mm)", "Acc (m/s^2)");
  for (const auto& [name, r] : results) {
    PrintRow(name, Fixed(r.frames ? r.error_sum / r.frames * 1e3 : NAN, 2),
             Fixed(r.accel.count ? r.accel.mean : NAN, 2));
  }
  return 0;
}

}  // namespace

void AddEvalFields(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "fields", "Interaction-field mean distance error and acceleration error");
  auto a = std::make_shared<FieldsArgs>();
  sub->add_option("--pred", a->pred, "Predicted fields (hoikit fields JSON)")->required();
  sub->add_option("--gt", a->gt, "True fields (hoikit fields JSON)")->required();
  sub->add_option("--fps", a->fps, "Frame rate for the acceleration error (m/s^2)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout");
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
