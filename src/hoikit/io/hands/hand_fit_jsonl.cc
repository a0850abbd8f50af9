#include "hoikit/io/hands/hand_fit_jsonl.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

template <typename V>
json Values(const V& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

Eigen::VectorXd ReadValues(const json& a) {
  Eigen::VectorXd v(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) v(i) = a.at(i).get<double>();
  return v;
}

Eigen::Vector3d ReadVector3(const json& a) {
  if (a.size() != 3) throw std::invalid_argument("expected 3 values");
  return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()};
}

}  // namespace

std::string HandFitLine(const FittedRow& row) {
  json hands = json::array();
  for (const FittedHandRecord& h : row.hands) {
    json keypoints = json::array();
    for (const Eigen::Vector3d& p : h.fit.keypoints) keypoints.push_back(Values(p));
    const FittedHandFrame& f = h.fit;
    hands.push_back(
        {{"side", h.side == HandSide::kLeft ? "left" : "right"},
         {"pose_space",
          {{"pca_components", h.space.pca_components},
           {"flat_hand_mean", h.space.flat_hand_mean}}},
         {"shape", Values(h.shape)},
         {"global_rotation", Values(f.global_rotation)},
         {"hand_pose", Values(f.hand_pose)},
         {"translation", Values(f.translation)},
         {"keypoints", keypoints},
         {"residuals",
          {{"observations", f.num_observations},
           {"reprojection_px", f.reprojection_px},
           {"keypoints3d", f.num_keypoints3d},
           {"keypoint3d_mm", 1000.0 * f.keypoint3d_m},
           {"penetration_mm", 1000.0 * f.penetration_m},
           {"contact_vertices", f.contact_vertices}}}});
  }
  return json{{"frame", row.frame}, {"t", row.t}, {"hands", hands}}.dump();
}

void WriteHandFitJsonl(const fs::path& path, const std::vector<FittedRow>& rows) {
  std::string text;
  for (const FittedRow& row : rows) text += HandFitLine(row) + '\n';
  if (path.has_parent_path()) CreateOutputFolder(path.parent_path());
  WriteFileAtomic(path, text);
}

std::vector<FittedRow> ReadHandFitJsonl(const fs::path& path) {
  RequireInputFile(path, "run hoikit hands fit first");
  std::ifstream in(path);
  if (!in) ThrowCannotRead(path);
  std::vector<FittedRow> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::string field;
    try {
      const json object = json::parse(line);
      FittedRow row;
      field = "frame";
      row.frame = object.at("frame").get<std::int64_t>();
      field = "t";
      row.t = object.at("t").get<double>();
      for (const json& hand : object.at("hands")) {
        FittedHandRecord h;
        field = "side";
        const std::string side = hand.at("side").get<std::string>();
        if (side != "left" && side != "right") throw std::invalid_argument("not left or right");
        h.side = side == "left" ? HandSide::kLeft : HandSide::kRight;
        field = "pose_space";
        h.space.pca_components = hand.at("pose_space").at("pca_components").get<int>();
        h.space.flat_hand_mean = hand.at("pose_space").at("flat_hand_mean").get<bool>();
        field = "shape";
        h.shape = ReadValues(hand.at("shape"));
        field = "global_rotation";
        h.fit.global_rotation = ReadVector3(hand.at("global_rotation"));
        field = "hand_pose";
        h.fit.hand_pose = ReadValues(hand.at("hand_pose"));
        field = "translation";
        h.fit.translation = ReadVector3(hand.at("translation"));
        field = "keypoints";
        const json& keypoints = hand.at("keypoints");
        if (keypoints.size() != kNumHandKeypoints) throw std::invalid_argument("not 21 keypoints");
        for (int k = 0; k < kNumHandKeypoints; ++k) h.fit.keypoints[k] = ReadVector3(keypoints.at(k));
        field = "residuals";
        const json& r = hand.at("residuals");
        h.fit.num_observations = r.at("observations").get<int>();
        h.fit.reprojection_px = r.at("reprojection_px").get<double>();
        h.fit.num_keypoints3d = r.at("keypoints3d").get<int>();
        h.fit.keypoint3d_m = r.at("keypoint3d_mm").get<double>() / 1000.0;
        h.fit.penetration_m = r.at("penetration_mm").get<double>() / 1000.0;
        h.fit.contact_vertices = r.at("contact_vertices").get<int>();
        row.hands.push_back(std::move(h));
      }
      rows.push_back(std::move(row));
    } catch (const std::exception& e) {
      ThrowBadInput(e.what(), {path.string(), number, field});
    }
  }
  return rows;
}

}  // namespace hoikit
