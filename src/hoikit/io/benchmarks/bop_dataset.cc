#include "hoikit/io/benchmarks/bop_dataset.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/bop_files.h"
#include "hoikit/io/benchmarks/ply_reader.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

int SceneIdOf(const fs::path& scene_gt, int fallback) {
  const std::string name = scene_gt.parent_path().filename().string();
  if (!name.empty() && std::all_of(name.begin(), name.end(), ::isdigit))
    return std::stoi(name);
  return fallback < 0 ? 0 : fallback;
}

}  // namespace

std::vector<PoseRecord> ReadBopGroundTruth(const fs::path& gt, int scene_id,
                                           bool mm_to_m) {
  std::vector<PoseRecord> records;
  if (fs::is_directory(gt)) {
    for (const auto& entry : fs::recursive_directory_iterator(gt)) {
      if (entry.path().filename() != "scene_gt.json") continue;
      const std::vector<PoseRecord> s =
          ReadBopSceneGt(entry.path().string(), SceneIdOf(entry.path(), -1), mm_to_m);
      records.insert(records.end(), s.begin(), s.end());
    }
    if (records.empty())
      ThrowBadInput("no scene_gt.json with instances under the folder",
                    ErrorLocation(gt.string()));
    return records;
  }
  const int scene = scene_id >= 0 ? scene_id : SceneIdOf(gt, -1);
  return ReadBopSceneGt(gt.string(), scene, mm_to_m);
}

std::map<int, ObjectModel> ReadBopModels(const fs::path& dir, bool mm_to_m,
                                         const std::set<int>& needed) {
  if (!fs::is_directory(dir)) ThrowBadInput("not a folder", ErrorLocation(dir.string()));
  std::map<int, BopModelInfo> info;
  const fs::path info_path = dir / "models_info.json";
  if (fs::exists(info_path)) info = ReadBopModelsInfo(info_path.string(), mm_to_m);
  const std::regex name(R"(obj_0*(\d+)\.ply)");
  std::map<int, ObjectModel> models;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    const int id = std::stoi(m[1]);
    if (!needed.count(id)) continue;
    ObjectModel model;
    model.points = ReadPly(entry.path().string(), mm_to_m ? 1e-3 : 1.0).vertices;
    if (const auto it = info.find(id); it != info.end()) {
      model.diameter = it->second.diameter;
      model.symmetric = it->second.symmetric;
    }
    models[id] = std::move(model);
  }
  return models;
}

}  // namespace hoikit
