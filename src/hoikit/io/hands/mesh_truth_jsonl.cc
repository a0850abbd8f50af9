#include "hoikit/io/hands/mesh_truth_jsonl.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json Values(const Eigen::VectorXd& v) {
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

fs::path MeshTruthPath(const fs::path& session) {
  return session / "ground_truth" / "hand_meshes.jsonl";
}

void WriteMeshTruthJsonl(const fs::path& session, const std::vector<double>& true_time,
                         const MeshTruthFrames& frames) {
  std::string text;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    json hands = json::array();
    for (int s = 0; s < 2; ++s) {
      if (!frames[k][s]) continue;
      const MeshHandTruth& h = *frames[k][s];
      // 0.1 micrometre: far below any error measured against it, a third of the size.
      std::string vertices = "[";
      for (Eigen::Index v = 0; v < h.vertices.cols(); ++v) {
        vertices += fmt::format("{}[{:.7f},{:.7f},{:.7f}]", v > 0 ? "," : "",
                                h.vertices(0, v), h.vertices(1, v), h.vertices(2, v));
      }
      vertices += "]";
      json hand = {{"side", s == 0 ? "left" : "right"},
                   {"model", h.model},
                   {"shape", Values(h.parameters.shape)},
                   {"global_rotation", Values(h.parameters.global_rotation)},
                   {"hand_pose", Values(h.parameters.hand_pose)},
                   {"translation", Values(h.parameters.translation)},
                   {"vertices", json::parse(vertices)}};
      hands.push_back(std::move(hand));
    }
    text += json{{"true_frame", k}, {"t", true_time.at(k)}, {"hands", hands}}.dump();
    text += '\n';
  }
  WriteFileAtomic(MeshTruthPath(session), text);
}

bool HasMeshTruth(const fs::path& session) {
  std::error_code error;
  return fs::exists(MeshTruthPath(session), error);
}

MeshTruthFrames ReadMeshTruthJsonl(const fs::path& session) {
  const fs::path path = MeshTruthPath(session);
  std::ifstream in(path);
  if (!in) ThrowCannotRead(path, "cannot read the true hand meshes");
  MeshTruthFrames frames;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const json object = json::parse(line);
      std::array<std::optional<MeshHandTruth>, 2> hands;
      for (const json& hand : object.at("hands")) {
        const int s = hand.at("side") == "left" ? 0 : 1;
        MeshHandTruth h;
        h.model = hand.at("model").get<std::string>();
        h.parameters.shape = ReadValues(hand.at("shape"));
        h.parameters.global_rotation = ReadVector3(hand.at("global_rotation"));
        h.parameters.hand_pose = ReadValues(hand.at("hand_pose"));
        h.parameters.translation = ReadVector3(hand.at("translation"));
        const json& vertices = hand.at("vertices");
        h.vertices.resize(3, vertices.size());
        for (std::size_t v = 0; v < vertices.size(); ++v) {
          h.vertices.col(v) = ReadVector3(vertices.at(v));
        }
        hands[s] = std::move(h);
      }
      frames.push_back(std::move(hands));
    } catch (const std::exception& e) {
      ThrowBadInput(e.what(), {path.string(), number});
    }
  }
  return frames;
}

}  // namespace hoikit
