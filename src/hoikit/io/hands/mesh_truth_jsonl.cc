#include "hoikit/io/hands/mesh_truth_jsonl.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/base/json_lines.h"
#include "hoikit/io/base/json_value.h"
#include "hoikit/io/hands/hand_json.h"

namespace hoikit {

namespace fs = std::filesystem;
using nlohmann::json;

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
                   {"shape", JsonNumbers(h.parameters.shape)},
                   {"global_rotation", JsonNumbers(h.parameters.global_rotation)},
                   {"hand_pose", JsonNumbers(h.parameters.hand_pose)},
                   {"translation", JsonNumbers(h.parameters.translation)},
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
  MeshTruthFrames frames;
  ForEachJsonLine(path, [&](const json& object, const ErrorLocation& at) {
    std::array<std::optional<MeshHandTruth>, 2> hands;
    const ErrorLocation hands_at = JsonKey(at, "hands");
    const json& list = JsonArray(JsonMember(object, "hands", at), hands_at);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const ErrorLocation h_at = JsonIndex(hands_at, i);
      const json& hand = JsonObject(list[i], h_at);
      const std::string side =
          JsonString(JsonMember(hand, "side", h_at), JsonKey(h_at, "side"));
      if (side != "left" && side != "right") {
        ThrowBadInput("\"" + side + "\" is not left or right", JsonKey(h_at, "side"));
      }
      MeshHandTruth h;
      h.model = JsonString(JsonMember(hand, "model", h_at), JsonKey(h_at, "model"));
      HandMeshParameters& p = h.parameters;
      p.shape = ReadJsonNumbers(JsonMember(hand, "shape", h_at), JsonKey(h_at, "shape"));
      p.global_rotation = ReadJsonVector3(JsonMember(hand, "global_rotation", h_at),
                                          JsonKey(h_at, "global_rotation"));
      p.hand_pose = ReadJsonNumbers(JsonMember(hand, "hand_pose", h_at),
                                    JsonKey(h_at, "hand_pose"));
      p.translation = ReadJsonVector3(JsonMember(hand, "translation", h_at),
                                      JsonKey(h_at, "translation"));
      const ErrorLocation v_at = JsonKey(h_at, "vertices");
      const json& vertices = JsonArray(JsonMember(hand, "vertices", h_at), v_at);
      h.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
      for (std::size_t v = 0; v < vertices.size(); ++v) {
        h.vertices.col(static_cast<Eigen::Index>(v)) =
            ReadJsonVector3(vertices[v], JsonIndex(v_at, v));
      }
      hands[side == "left" ? 0 : 1] = std::move(h);
    }
    frames.push_back(std::move(hands));
  });
  return frames;
}

}  // namespace hoikit
