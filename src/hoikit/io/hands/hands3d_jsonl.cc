#include "hoikit/io/hands/hands3d_jsonl.h"

#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"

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

}  // namespace hoikit
