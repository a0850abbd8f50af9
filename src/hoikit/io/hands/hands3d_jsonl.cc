#include "hoikit/io/hands/hands3d_jsonl.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/base/json_lines.h"
#include "hoikit/io/base/json_value.h"

namespace hoikit {

using nlohmann::json;

std::vector<std::string> Hands3dLines(const ViewSet& views, const SyncMatches& matches,
                                      int reference_column, const HandBatch& batch,
                                      const BatchTriangulation& result) {
  std::vector<std::string> lines;
  std::size_t p = 0;
  const std::size_t num_points = batch.keys.size();
  while (p < num_points) {
    const std::uint32_t row = batch.keys[p].row;
    json hands = json::array();
    while (p < num_points && batch.keys[p].row == row) {
      const HandSide side = batch.keys[p].side;
      json keypoints = json::array();
      std::map<std::string, json> valid;
      for (; p < num_points && batch.keys[p].row == row && batch.keys[p].side == side;
           ++p) {
        const RobustPoint& point = result.points[p];
        const int k = batch.keys[p].keypoint;
        const std::span<const ViewObservation> observations = batch.batch.Point(p);
        for (std::size_t i = 0; i < observations.size(); ++i) {
          json& flags = valid[views.views[observations[i].view].name];
          if (flags.is_null()) flags = json::array();
          while (flags.size() <= static_cast<std::size_t>(k)) flags.push_back(0);
          flags[k] = point.ok() && (point.valid >> i & 1) ? 1 : 0;
        }
        if (!point.ok()) {
          keypoints.push_back(nullptr);
          continue;
        }
        const Eigen::Vector3d& x = point.point_in_rig;
        keypoints.push_back(json::array(
            {x.x(), x.y(), x.z(), point.reprojection_error_px, point.num_valid}));
      }
      for (auto& [camera, flags] : valid) {
        while (flags.size() < kNumHandKeypoints) flags.push_back(0);
      }
      json hand;
      hand["side"] = std::string(HandSideName(side));
      hand["keypoints"] = std::move(keypoints);
      hand["valid"] = valid;
      hands.push_back(std::move(hand));
    }
    json object;
    const std::int64_t frame = matches.row_frames[row][reference_column];
    object["frame"] = frame == kNoFrame ? static_cast<std::int64_t>(row) : frame;
    object["row"] = row;
    object["t"] = matches.row_time[row];
    object["hands"] = std::move(hands);
    lines.push_back(object.dump());
  }
  return lines;
}

void WriteHands3dJsonl(const std::filesystem::path& path,
                       const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) {
    text += line;
    text += '\n';
  }
  WriteFileAtomic(path, text);
}

namespace {

Hand3dRecord ReadHand(const json& hand, const ErrorLocation& at) {
  JsonObject(hand, at);
  Hand3dRecord out;
  const ErrorLocation side_at = JsonKey(at, "side");
  const std::string side = JsonString(JsonMember(hand, "side", at), side_at);
  const std::optional<HandSide> parsed = ParseHandSide(side);
  if (!parsed) ThrowBadInput("\"" + side + "\" is not left or right", side_at);
  out.side = *parsed;
  const ErrorLocation points_at = JsonKey(at, "keypoints");
  const json& points = JsonArray(JsonMember(hand, "keypoints", at), points_at,
                                 kNumHandKeypoints);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    if (points[k].is_null()) continue;
    const ErrorLocation p_at = JsonIndex(points_at, k);
    const json& p = JsonArray(points[k], p_at, 5);
    out.points[k] = Eigen::Vector3d(JsonDouble(p[0], JsonIndex(p_at, 0)),
                                    JsonDouble(p[1], JsonIndex(p_at, 1)),
                                    JsonDouble(p[2], JsonIndex(p_at, 2)));
    out.reprojection_error_px[k] = JsonDouble(p[3], JsonIndex(p_at, 3));
    out.valid_views[k] = static_cast<int>(JsonInteger(p[4], JsonIndex(p_at, 4), 0));
  }
  const ErrorLocation valid_at = JsonKey(at, "valid");
  for (const auto& [camera, flags] :
       JsonObject(JsonMember(hand, "valid", at), valid_at).items()) {
    const ErrorLocation c_at = JsonKey(valid_at, camera);
    JsonArray(flags, c_at, kNumHandKeypoints);
    std::array<bool, kNumHandKeypoints>& v = out.valid[camera];
    for (int k = 0; k < kNumHandKeypoints; ++k)
      v[k] = JsonInteger(flags[k], JsonIndex(c_at, k), 0, 1) == 1;
  }
  return out;
}

}  // namespace

std::vector<Hands3dRow> ReadHands3dJsonl(const std::filesystem::path& path) {
  RequireInputFile(path, "run hoikit hands triangulate first");
  std::vector<Hands3dRow> rows;
  ForEachJsonLine(path, [&](const json& object, const ErrorLocation& at) {
    Hands3dRow row;
    row.frame = JsonInteger(JsonMember(object, "frame", at), JsonKey(at, "frame"),
                            INT64_MIN, INT64_MAX);
    row.t = JsonDouble(JsonMember(object, "t", at), JsonKey(at, "t"));
    const ErrorLocation hands_at = JsonKey(at, "hands");
    const json& hands = JsonArray(JsonMember(object, "hands", at), hands_at);
    for (std::size_t i = 0; i < hands.size(); ++i)
      row.hands.push_back(ReadHand(hands[i], JsonIndex(hands_at, i)));
    rows.push_back(std::move(row));
  });
  return rows;
}

}  // namespace hoikit
