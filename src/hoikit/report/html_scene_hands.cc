// The hands of the 3D scene's data (html_sections.h HandsSceneJson): triangulated
// keypoints per frame with the bones of hand/skeleton.h, the true keypoints, and the
// fitted meshes (faces once per side, vertices per frame, 0.1 mm).
#include <algorithm>
#include <cmath>
#include <set>

#include "hoikit/hand/skeleton.h"
#include "hoikit/report/html_sections.h"

namespace hoikit {
namespace {

using nlohmann::json;

// A hand with a bone to draw: both ends of some bone triangulated.
bool HasBone(const Hand3dRecord& hand) {
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    if (kHandParent[k] >= 0 && hand.points[k] && hand.points[kHandParent[k]]) return true;
  }
  return false;
}

double Round(double metres) { return std::round(metres * 1e4) / 1e4; }

json Point(const Eigen::Vector3d& p) {
  return {Round(p.x()), Round(p.y()), Round(p.z())};
}

}  // namespace

json HandsSceneJson(const HandsReportData& h) {
  json bones = json::array();
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    if (kHandParent[k] >= 0) bones.push_back({kHandParent[k], k});
  }
  json out = {{"bones", bones},
              {"frames", json::object()},
              {"true_frames", json::object()},
              {"meshes", json::object()},
              {"mesh_faces", json::object()}};
  if (h.keypoints3d) {
    for (const Hands3dRow& row : *h.keypoints3d) {
      const std::string key = std::to_string(row.frame);
      for (const Hand3dRecord& hand : row.hands) {
        if (!HasBone(hand)) continue;
        json points = json::array();
        for (const auto& p : hand.points) points.push_back(p ? Point(*p) : json());
        out["frames"][key].push_back(
            {{"side", std::string(HandSideName(hand.side))}, {"points", points}});
      }
      if (!h.truth) continue;
      const auto true_hands = TrueHandsAt(*h.truth, row.frame);
      if (!true_hands) continue;
      for (const Hand3dRecord& hand : row.hands) {
        json points = json::array();
        for (const Eigen::Vector3d& p :
             (*true_hands)[hand.side == HandSide::kLeft ? 0 : 1])
          points.push_back(Point(p));
        out["true_frames"][key].push_back(
            {{"side", std::string(HandSideName(hand.side))}, {"points", points}});
      }
    }
  }
  for (const auto& [frame, meshes] : h.meshes) {
    for (const HandMeshFrame& mesh : meshes) {
      const std::string side(HandSideName(mesh.side));
      if (!out["mesh_faces"].contains(side)) {
        json faces = json::array();
        for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f)
          for (int k = 0; k < 3; ++k) faces.push_back(mesh.faces(k, f));
        out["mesh_faces"][side] = std::move(faces);
      }
      json vertices = json::array();
      for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
        for (int k = 0; k < 3; ++k) vertices.push_back(Round(mesh.vertices(k, v)));
      out["meshes"][std::to_string(frame)].push_back(
          {{"side", side}, {"vertices", std::move(vertices)}});
    }
  }
  return out;
}

std::vector<std::int64_t> HandsSceneFrames(const HandsReportData& h) {
  std::set<std::int64_t> frames;
  if (h.keypoints3d) {
    for (const Hands3dRow& row : *h.keypoints3d) {
      if (std::any_of(row.hands.begin(), row.hands.end(), HasBone))
        frames.insert(row.frame);
    }
  }
  for (const auto& [frame, meshes] : h.meshes) frames.insert(frame);
  return {frames.begin(), frames.end()};
}

}  // namespace hoikit
