#include "hoikit/io/hands/hand_fit_jsonl.h"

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

std::string HandFitLine(const FittedRow& row) {
  json hands = json::array();
  for (const FittedHandRecord& h : row.hands) {
    json keypoints = json::array();
    for (const Eigen::Vector3d& p : h.fit.keypoints) keypoints.push_back(JsonNumbers(p));
    const FittedHandFrame& f = h.fit;
    hands.push_back({{"side", h.side == HandSide::kLeft ? "left" : "right"},
                     {"pose_space",
                      {{"pca_components", h.space.pca_components},
                       {"flat_hand_mean", h.space.flat_hand_mean}}},
                     {"shape", JsonNumbers(h.shape)},
                     {"global_rotation", JsonNumbers(f.global_rotation)},
                     {"hand_pose", JsonNumbers(f.hand_pose)},
                     {"translation", JsonNumbers(f.translation)},
                     {"keypoints", keypoints},
                     {"residuals",
                      {{"observations", f.num_observations},
                       {"reprojection_px", f.reprojection_px},
                       {"keypoints3d", f.num_keypoints3d},
                       {"keypoint3d_mm", 1000.0 * f.keypoint3d_m},
                       {"penetration_mm", 1000.0 * f.penetration_m},
                       {"contact_vertices", f.contact_vertices}}}});
  }
  json line = {{"frame", row.frame}};
  if (!row.camera.empty()) line["camera"] = row.camera;
  line["t"] = row.t;
  line["hands"] = std::move(hands);
  return line.dump();
}

void WriteHandFitJsonl(const fs::path& path, const std::vector<FittedRow>& rows) {
  std::string text;
  for (const FittedRow& row : rows) text += HandFitLine(row) + '\n';
  if (path.has_parent_path()) CreateOutputFolder(path.parent_path());
  WriteFileAtomic(path, text);
}

std::vector<FittedRow> ReadHandFitJsonl(const fs::path& path) {
  RequireInputFile(path, "run hoikit hands fit first");
  std::vector<FittedRow> rows;
  ForEachJsonLine(path, [&](const json& object, const ErrorLocation& at) {
    FittedRow row;
    row.frame = JsonInteger(JsonMember(object, "frame", at), JsonKey(at, "frame"),
                            INT64_MIN, INT64_MAX);
    if (object.contains("camera")) {
      row.camera = JsonString(object["camera"], JsonKey(at, "camera"));
    }
    row.t = JsonDouble(JsonMember(object, "t", at), JsonKey(at, "t"));
    const ErrorLocation hands_at = JsonKey(at, "hands");
    const json& hands = JsonArray(JsonMember(object, "hands", at), hands_at);
    for (std::size_t i = 0; i < hands.size(); ++i) {
      const ErrorLocation h_at = JsonIndex(hands_at, i);
      const json& hand = JsonObject(hands[i], h_at);
      FittedHandRecord h;
      const std::string side =
          JsonString(JsonMember(hand, "side", h_at), JsonKey(h_at, "side"));
      if (side != "left" && side != "right") {
        ThrowBadInput("\"" + side + "\" is not left or right", JsonKey(h_at, "side"));
      }
      h.side = side == "left" ? HandSide::kLeft : HandSide::kRight;
      const ErrorLocation space_at = JsonKey(h_at, "pose_space");
      const json& space = JsonObject(JsonMember(hand, "pose_space", h_at), space_at);
      h.space.pca_components = static_cast<int>(
          JsonInteger(JsonMember(space, "pca_components", space_at),
                      JsonKey(space_at, "pca_components"), 0, kMeshHandPoseDims));
      h.space.flat_hand_mean = JsonBool(JsonMember(space, "flat_hand_mean", space_at),
                                        JsonKey(space_at, "flat_hand_mean"));
      h.shape = ReadJsonNumbers(JsonMember(hand, "shape", h_at), JsonKey(h_at, "shape"));
      h.fit.global_rotation = ReadJsonVector3(JsonMember(hand, "global_rotation", h_at),
                                              JsonKey(h_at, "global_rotation"));
      h.fit.hand_pose =
          ReadJsonNumbers(JsonMember(hand, "hand_pose", h_at), JsonKey(h_at, "hand_pose"),
                          h.space.hand_pose_size());
      h.fit.translation = ReadJsonVector3(JsonMember(hand, "translation", h_at),
                                          JsonKey(h_at, "translation"));
      const ErrorLocation k_at = JsonKey(h_at, "keypoints");
      const json& keypoints =
          JsonArray(JsonMember(hand, "keypoints", h_at), k_at, kNumHandKeypoints);
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        h.fit.keypoints[k] = ReadJsonVector3(keypoints[k], JsonIndex(k_at, k));
      }
      const ErrorLocation r_at = JsonKey(h_at, "residuals");
      const json& r = JsonObject(JsonMember(hand, "residuals", h_at), r_at);
      const auto count = [&](const char* key) {
        return static_cast<int>(
            JsonInteger(JsonMember(r, key, r_at), JsonKey(r_at, key), 0));
      };
      const auto number_of = [&](const char* key) {
        return JsonDouble(JsonMember(r, key, r_at), JsonKey(r_at, key));
      };
      h.fit.num_observations = count("observations");
      h.fit.reprojection_px = number_of("reprojection_px");
      h.fit.num_keypoints3d = count("keypoints3d");
      h.fit.keypoint3d_m = number_of("keypoint3d_mm") / 1000.0;
      h.fit.penetration_m = number_of("penetration_mm") / 1000.0;
      h.fit.contact_vertices = count("contact_vertices");
      row.hands.push_back(std::move(h));
    }
    rows.push_back(std::move(row));
  });
  return rows;
}

}  // namespace hoikit
