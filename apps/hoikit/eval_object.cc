// hoikit eval object: 6-DoF object pose metrics of BOP and YCB-Video (ADD, ADD-S,
// their YCB-Video AUCs, < 2 cm, ADD(-S)-0.1D, rotation and translation errors).
#include <algorithm>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>

#include "commands.h"
#include "common.h"
#include "eval_format.h"
#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/bop_files.h"
#include "hoikit/io/benchmarks/ply_reader.h"
#include "hoikit/metrics/object_eval.h"

namespace hoikit::cli {
namespace {

namespace fs = std::filesystem;

struct ObjectArgs {
  std::string pred, gt, models;
  std::string units = "mm";
  std::string symmetric;  // comma-separated object ids
  int scene_id = -1;
  bool json = false;
};

int SceneIdOf(const fs::path& scene_gt, int fallback) {
  const std::string name = scene_gt.parent_path().filename().string();
  if (!name.empty() && std::all_of(name.begin(), name.end(), ::isdigit))
    return std::stoi(name);
  return fallback < 0 ? 0 : fallback;
}

std::vector<PoseRecord> ReadGroundTruth(const ObjectArgs& a, bool mm) {
  std::vector<PoseRecord> gt;
  if (fs::is_directory(a.gt)) {
    for (const auto& entry : fs::recursive_directory_iterator(a.gt)) {
      if (entry.path().filename() != "scene_gt.json") continue;
      const std::vector<PoseRecord> s =
          ReadBopSceneGt(entry.path().string(), SceneIdOf(entry.path(), -1), mm);
      gt.insert(gt.end(), s.begin(), s.end());
    }
    if (gt.empty())
      ThrowBadInput("no scene_gt.json with instances under the folder",
                    ErrorLocation(a.gt));
    return gt;
  }
  const int scene = a.scene_id >= 0 ? a.scene_id : SceneIdOf(fs::path(a.gt), -1);
  return ReadBopSceneGt(a.gt, scene, mm);
}

std::map<int, ObjectModel> ReadModels(const ObjectArgs& a, bool mm,
                                               const std::set<int>& needed) {
  if (!fs::is_directory(a.models)) ThrowIo("not a folder", ErrorLocation(a.models));
  std::map<int, BopModelInfo> info;
  const fs::path info_path = fs::path(a.models) / "models_info.json";
  if (fs::exists(info_path)) info = ReadBopModelsInfo(info_path.string(), mm);
  std::set<int> symmetric;
  std::stringstream ss(a.symmetric);
  for (std::string id; std::getline(ss, id, ',');) {
    try {
      symmetric.insert(std::stoi(id));
    } catch (const std::exception&) {
      ThrowUsage("--symmetric takes comma-separated object ids, not '" + id + "'");
    }
  }
  const std::regex name(R"(obj_0*(\d+)\.ply)");
  std::map<int, ObjectModel> models;
  for (const auto& entry : fs::directory_iterator(a.models)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    const int id = std::stoi(m[1]);
    if (!needed.count(id)) continue;
    ObjectModel model;
    model.points = ReadPly(entry.path().string(), mm ? 1e-3 : 1.0).vertices;
    if (const auto it = info.find(id); it != info.end()) {
      model.diameter = it->second.diameter;
      model.symmetric = it->second.symmetric;
    }
    if (!a.symmetric.empty()) model.symmetric = symmetric.count(id) > 0;
    models[id] = std::move(model);
  }
  return models;
}

nlohmann::json MetricsJson(const ObjectMetrics& m) {
  return {{"instances", m.instances},
          {"missing", m.missing},
          {"add_auc", m.add_auc},
          {"adds_auc", m.adds_auc},
          {"add_below_2cm", m.add_below_2cm},
          {"adds_below_2cm", m.adds_below_2cm},
          {"add_s_0_1d", m.add_or_adds_01d},
          {"mean_rotation_error_deg", m.mean_rotation_error * 180.0 / std::numbers::pi},
          {"mean_translation_error_mm", m.mean_translation_error * 1e3}};
}

void PrintMetrics(const std::string& name, const ObjectMetrics& m) {
  std::printf("  %-8s %6d %6d %9s %9s %9s %9s %9s %8s %8s\n", name.c_str(), m.instances,
              m.missing, Fixed(m.adds_auc * 100, 2).c_str(),
              Fixed(m.add_auc * 100, 2).c_str(), Fixed(m.adds_below_2cm * 100, 2).c_str(),
              Fixed(m.add_below_2cm * 100, 2).c_str(),
              Fixed(m.add_or_adds_01d * 100, 2).c_str(),
              Fixed(m.mean_rotation_error * 180.0 / std::numbers::pi, 2).c_str(),
              Fixed(m.mean_translation_error * 1e3, 2).c_str());
}

int Run(const ObjectArgs& a) {
  const bool mm = a.units == "mm";
  const std::vector<PoseRecord> gt = ReadGroundTruth(a, mm);
  const std::vector<PoseRecord> est = ReadBopResultsCsv(a.pred, mm);
  if (est.empty()) ThrowBadInput("no estimates", ErrorLocation(a.pred));
  std::set<int> needed;
  for (const PoseRecord& r : gt) needed.insert(r.object_id);
  const std::map<int, ObjectModel> models = ReadModels(a, mm, needed);
  for (const int id : needed) {
    if (!models.count(id)) {
      ThrowBadInput("no model obj_" + std::to_string(id) + ".ply for object " +
                        std::to_string(id) + " of the ground truth",
                    ErrorLocation(a.models));
    }
  }
  const ObjectEvalSummary s = EvaluateObjects(gt, est, models);
  for (std::size_t i = 0; i < s.failures.size() && i < 10; ++i) {
    std::fprintf(stderr, "hoikit eval object: %s (counted as failed)\n",
                 s.failures[i].c_str());
  }
  for (const int id : s.unknown_objects) {
    std::fprintf(stderr,
                 "hoikit eval object: estimates of object %d, which has no model or "
                 "ground truth, ignored\n",
                 id);
  }
  if (a.json) {
    nlohmann::json j = MetricsJson(s.all);
    j["failures"] = s.failures;
    for (const auto& [id, m] : s.per_object)
      j["per_object"][std::to_string(id)] = MetricsJson(m);
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf(
      "hoikit eval object: %d instances, %d without a finite estimate (AUC as the "
      "YCB-Video toolbox, 0-10 cm)\n\n",
      s.all.instances, s.all.missing);
  std::printf("  %-8s %6s %6s %9s %9s %9s %9s %9s %8s %8s\n", "object", "inst", "miss",
              "ADD-S AUC", "ADD AUC", "ADD-S<2cm", "ADD<2cm", "ADD(-S).1D", "RE(deg)",
              "TE(mm)");
  for (const auto& [id, m] : s.per_object) PrintMetrics(std::to_string(id), m);
  PrintMetrics("all", s.all);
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
