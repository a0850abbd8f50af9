#include "hoikit/io/benchmarks/bop_files.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/io/base/json_value.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"

namespace hoikit {
namespace {

using nlohmann::json;

std::vector<double> Numbers(const std::string& cell, const std::string& path, int line,
                            const std::string& field) {
  std::istringstream in(cell);
  std::vector<double> v;
  std::string token;
  while (in >> token) {
    try {
      v.push_back(std::stod(token));
    } catch (const std::exception&) {
      if (token == "nan" || token == "NaN") {
        v.push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        ThrowBadInput("not a number: '" + token + "'", ErrorLocation(path, line, field));
      }
    }
  }
  return v;
}

json ParseJsonFile(const std::string& path) {
  return ParseJsonText(ReadNonEmptyFile(path), ErrorLocation(path));
}

}  // namespace

std::vector<PoseRecord> ReadBopResultsCsv(const std::string& path,
                                                   bool mm_to_m) {
  std::istringstream in(ReadNonEmptyFile(path));
  std::string line;
  std::vector<PoseRecord> out;
  const double unit = mm_to_m ? 1e-3 : 1.0;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line_no == 1 && line.rfind("scene_id", 0) == 0) continue;  // header
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() < 6) {
      ThrowBadInput("expected scene_id,im_id,obj_id,score,R,t,time; found " +
                        std::to_string(cells.size()) + " fields",
                    ErrorLocation(path, line_no));
    }
    PoseRecord r;
    try {
      r.scene_id = std::stoi(cells[0]);
      r.image_id = std::stoi(cells[1]);
      r.object_id = std::stoi(cells[2]);
      r.score = std::stod(cells[3]);
    } catch (const std::exception&) {
      ThrowBadInput("malformed scene_id, im_id, obj_id or score",
                    ErrorLocation(path, line_no));
    }
    const std::vector<double> rot = Numbers(cells[4], path, line_no, "R");
    const std::vector<double> t = Numbers(cells[5], path, line_no, "t");
    if (rot.size() != 9) {
      ThrowBadInput("R has " + std::to_string(rot.size()) + " values, expected 9",
                    ErrorLocation(path, line_no, "R"));
    }
    if (t.size() != 3) {
      ThrowBadInput("t has " + std::to_string(t.size()) + " values, expected 3",
                    ErrorLocation(path, line_no, "t"));
    }
    for (int i = 0; i < 9; ++i) r.pose.rotation(i / 3, i % 3) = rot[i];
    for (int i = 0; i < 3; ++i) r.pose.translation[i] = t[i] * unit;
    out.push_back(r);
  }
  return out;
}

std::vector<PoseRecord> ReadBopSceneGt(const std::string& path, int scene_id,
                                                bool mm_to_m) {
  const json j = ParseJsonFile(path);
  if (!j.is_object()) ThrowBadInput("expected {\"im_id\": [...]}", ErrorLocation(path));
  const double unit = mm_to_m ? 1e-3 : 1.0;
  std::vector<PoseRecord> out;
  for (const auto& [key, list] : j.items()) {
    int image_id = 0;
    try {
      image_id = std::stoi(key);
    } catch (const std::exception&) {
      ThrowBadInput("image key is not a number", ErrorLocation(path, 0, key));
    }
    JsonArray(list, ErrorLocation(path, 0, key));
    for (std::size_t k = 0; k < list.size(); ++k) {
      const json& g = list[k];
      const ErrorLocation at(path, 0, key + "[" + std::to_string(k) + "]");
      const json& rotation = JsonArray(JsonMember(g, "cam_R_m2c", at),
                                       JsonKey(at, "cam_R_m2c"), 9);
      const json& translation = JsonArray(JsonMember(g, "cam_t_m2c", at),
                                          JsonKey(at, "cam_t_m2c"), 3);
      PoseRecord r;
      r.scene_id = scene_id;
      r.image_id = image_id;
      r.object_id = static_cast<int>(JsonInteger(JsonMember(g, "obj_id", at),
                                                 JsonKey(at, "obj_id")));
      for (int i = 0; i < 9; ++i) {
        r.pose.rotation(i / 3, i % 3) =
            JsonDouble(rotation[i], JsonIndex(JsonKey(at, "cam_R_m2c"), i));
      }
      for (int i = 0; i < 3; ++i) {
        r.pose.translation[i] =
            JsonDouble(translation[i], JsonIndex(JsonKey(at, "cam_t_m2c"), i)) * unit;
      }
      out.push_back(r);
    }
  }
  return out;
}

std::map<int, BopModelInfo> ReadBopModelsInfo(const std::string& path, bool mm_to_m) {
  const json j = ParseJsonFile(path);
  JsonObject(j, ErrorLocation(path));
  std::map<int, BopModelInfo> out;
  for (const auto& [key, info] : j.items()) {
    BopModelInfo m;
    JsonObject(info, ErrorLocation(path, 0, key));
    if (info.contains("diameter")) {
      m.diameter = JsonDouble(info["diameter"], ErrorLocation(path, 0, key + ".diameter")) *
                   (mm_to_m ? 1e-3 : 1.0);
    }
    m.symmetric =
        (info.contains("symmetries_discrete") && !info["symmetries_discrete"].empty()) ||
        (info.contains("symmetries_continuous") &&
         !info["symmetries_continuous"].empty());
    try {
      out[std::stoi(key)] = m;
    } catch (const std::exception&) {
      ThrowBadInput("object key is not a number", ErrorLocation(path, 0, key));
    }
  }
  return out;
}

}  // namespace hoikit
