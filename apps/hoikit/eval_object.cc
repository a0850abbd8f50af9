// hoikit eval object: 6-DoF object pose metrics of BOP and YCB-Video (ADD, ADD-S,
// their YCB-Video AUCs, < 2 cm, ADD(-S)-0.1D, rotation and translation errors)
// (pipeline/eval_object_stage.h).
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>

#include "command.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/eval_object_stage.h"
#include "hoikit/report/eval_report.h"

namespace hoikit::cli {
namespace {

struct ObjectArgs {
  std::string pred, gt, models;
  std::string units = "mm";
  std::string symmetric;  // comma-separated object ids
  int scene_id = -1;
  bool json = false;
};

int Run(const ObjectArgs& a) {
  EvalObjectOptions options;
  options.millimetres = a.units == "mm";
  if (a.scene_id >= 0) options.scene_id = a.scene_id;
  if (!a.symmetric.empty()) {
    std::set<int> symmetric;
    std::stringstream ss(a.symmetric);
    for (std::string id; std::getline(ss, id, ',');) {
      try {
        symmetric.insert(std::stoi(id));
      } catch (const std::exception&) {
        ThrowUsage("--symmetric takes comma-separated object ids, not '" + id + "'");
      }
    }
    options.symmetric = std::move(symmetric);
  }
  const EvalObjectSummary summary =
      EvaluateObjectFiles({a.pred, a.gt, a.models}, options);
  PrintEvalObjectWarnings(summary, stderr);
  if (a.json) {
    std::printf("%s\n", EvalObjectJson(summary).dump(2).c_str());
  } else {
    PrintEvalObject(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddEvalObject(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "object", "Object pose metrics: ADD, ADD-S, YCB-Video AUC, <2 cm, ADD(-S)-0.1D");
  auto a = std::make_shared<ObjectArgs>();
  sub->add_option("--pred", a->pred,
                  "BOP result CSV (scene_id,im_id,obj_id,score,R,t,time)")
      ->required();
  sub->add_option("--gt", a->gt, "A scene_gt.json, or a folder of <scene>/scene_gt.json")
      ->required();
  sub->add_option("--models", a->models,
                  "Folder of obj_NNNNNN.ply (and models_info.json)")
      ->required();
  sub->add_option("--units", a->units, "Unit of translations and models: mm (BOP) or m")
      ->check(CLI::IsMember({"mm", "m"}));
  sub->add_option("--symmetric", a->symmetric,
                  "Comma-separated ids of symmetric objects (default: models_info.json)");
  sub->add_option("--scene-id", a->scene_id, "Scene id of a single scene_gt.json");
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout");
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
