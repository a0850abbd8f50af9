// hoikit eval hand: hand pose and shape metrics of FreiHAND, HO-3D and DexYCB, and of
// `hoikit hands fit`'s output against a simulated session (pipeline/eval_hand_stage.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/eval_hand_stage.h"
#include "hoikit/report/eval_report.h"
#include "option_checks.h"

namespace hoikit::cli {
namespace {

struct HandArgs {
  std::string pred, gt, gt_xyz, gt_verts, left_model, right_model;
  std::string format = "freihand";
  bool json = false;
  bool proper_rotation = false;
  bool allow_other_mesh = false;
  double fps = 0.0;
};

int Run(const HandArgs& a) {
  EvalHandOptions options;
  options.format = a.format == "ho3d"       ? HandBenchmark::kHo3d
                   : a.format == "dexycb"   ? HandBenchmark::kDexYcb
                   : a.format == "hoikit"   ? HandBenchmark::kHoikit
                   : a.format == "hand-fit" ? HandBenchmark::kHandFit
                                            : HandBenchmark::kFreiHand;
  options.hand_models = {a.left_model, a.right_model};
  options.proper_rotation = a.proper_rotation;
  options.allow_other_mesh = a.allow_other_mesh;
  options.fps = a.fps;
  const EvalHandSummary summary =
      EvaluateHandFiles({a.pred, a.gt, a.gt_xyz, a.gt_verts}, options);
  PrintEvalHandFailures(summary, stderr);
  if (summary.eval.num_evaluated == 0)
    ThrowBadInput("no frame could be evaluated", ErrorLocation(a.pred));
  if (a.json) {
    std::printf("%s\n", EvalHandJson(summary).dump(2).c_str());
  } else {
    PrintEvalHand(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddEvalHand(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "hand", "Hand keypoint and mesh metrics: MPJPE, PA-MPJPE, PA-MPVPE, AUC, F@5/F@15");
  auto a = std::make_shared<HandArgs>();
  sub->add_option("--pred", a->pred,
                  "Predictions (pred.json, DexYCB text, hoikit JSON, or hands fit's "
                  "hands/hand_fit.jsonl)")
      ->required();
  sub->add_option("--gt", a->gt,
                  "Ground truth shaped like the predictions (hand-fit: the simulated "
                  "session's folder, with ground_truth/)");
  sub->add_option("--gt-xyz", a->gt_xyz,
                  "FreiHAND/HO-3D evaluation_xyz.json (instead of --gt)");
  sub->add_option("--gt-verts", a->gt_verts, "FreiHAND/HO-3D evaluation_verts.json");
  sub->add_option("--format", a->format, "freihand | ho3d | dexycb | hoikit | hand-fit")
      ->capture_default_str()
      ->check(CLI::IsMember({"freihand", "ho3d", "dexycb", "hoikit", "hand-fit"}));
  sub->add_option("--left-model", a->left_model,
                  "hand-fit: the left hand's model the fit used (.hkm; default: hoikit's "
                  "stand-in), to pose the fitted meshes");
  sub->add_option("--right-model", a->right_model,
                  "hand-fit: the right hand's model the fit used (.hkm; default: "
                  "hoikit's stand-in)");
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout");
  sub->add_flag(
      "--proper-rotation", a->proper_rotation,
      "PA alignment with det(R) = +1 (default: FreiHAND's, reflections allowed)");
  sub->add_flag("--allow-other-mesh", a->allow_other_mesh,
                "Accept a non-MANO vertex count (F-scores only, as FreiHAND)");
  sub->add_option("--fps", a->fps,
                  "Frames form one sequence at this rate, frames/s: acceleration errors "
                  "(0: none; not with hand-fit)")
      ->check(AtLeast(0));
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
