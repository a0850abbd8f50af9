#include "hoikit/report/handover_live_report.h"

#include "hoikit/hand/skeleton.h"
#include "hoikit/io/handover/results_jsonl.h"

namespace hoikit {

using nlohmann::json;

namespace {

json BoxJson(const PixelBox& b) { return {b.x0, b.y0, b.x1, b.y1}; }

json Values(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

json HandNetworkJson(const GatedHandNetworkResult& gated) {
  const HandNetworkResult& r = gated.result;
  json j = {{"hand", gated.hand},
            {"side", std::string(HandSideName(r.side))},
            {"type", r.type == HandNetworkOutput::kMano ? "mano" : "keypoints"}};
  if (r.type == HandNetworkOutput::kMano) {
    j["global_rotation"] = Values(r.full_pose.head<3>());
    j["hand_pose"] = Values(r.full_pose.tail<kMeshHandPoseDims>());
    j["shape"] = Values(r.shape);
    j["hand_mean"] = r.space.flat_hand_mean ? "flat" : "added";
    j["translation_m"] = Values(r.translation);
  }
  if (r.keypoints) {
    j["frame"] = r.in_camera ? "camera" : "wrist";
    json k = json::array();
    for (const Eigen::Vector3d& p : *r.keypoints) k.push_back({p.x(), p.y(), p.z()});
    j["keypoints_m"] = k;
  }
  if (r.pixels) {
    json k = json::array();
    for (const Eigen::Vector2d& p : *r.pixels) k.push_back({p.x(), p.y()});
    j["keypoints_px"] = k;
  }
  return j;
}

}  // namespace

std::string HandoverLiveFrameJson(const HandoverLiveFrame& frame) {
  json out = json::parse(HandoverFrameToJson(frame.result));
  json hands = json::array(), objects = json::array();
  for (const HandObservation& h : frame.input.hands) {
    hands.push_back({{"side", std::string(HandSideName(h.side))},
                     {"score", h.score},
                     {"box", BoxJson(h.box)}});
  }
  for (std::size_t i = 0; i < frame.input.objects.size(); ++i) {
    const ObjectObservation& o = frame.input.objects[i];
    json object = {{"class", o.class_name}, {"score", o.score}, {"box", BoxJson(o.box)}};
    if (frame.input.depth) {
      const bool known = i < frame.object_depth_m.size() && frame.object_depth_m[i];
      object["depth_m"] = known ? json(*frame.object_depth_m[i]) : json();
    }
    objects.push_back(object);
  }
  out["hands"] = hands;
  out["objects"] = objects;
  out["latency_ms"] = frame.latency_ms;
  if (!frame.image.empty()) out["image"] = frame.image;
  if (frame.hand_network) out["hand_network"] = HandNetworkJson(*frame.hand_network);
  return out.dump();
}

json HandoverLiveJson(const HandoverLiveSummary& s) {
  return {{"source", s.source},
          {"camera_guessed", s.camera_guessed},
          {"frames", s.frames},
          {"skipped", s.skipped},
          {"frames_with_hands", s.frames_with_hands},
          {"frames_with_objects", s.frames_with_objects},
          {"objects", s.objects},
          {"gated_frames", s.gated_frames},
          {"keypoint_runs", s.keypoint_runs},
          {"poses_ok", s.poses_ok},
          {"depth_ok", s.depth_ok},
          {"depth_missing", s.depth_missing},
          {"depth_bad", s.depth_bad},
          {"hand_network_runs", s.hand_network_runs},
          {"hand_network_failures", s.hand_network_failures},
          {"latency_median_ms", s.latency_median_ms},
          {"latency_p95_ms", s.latency_p95_ms},
          {"frame_ms", s.frame_ms},
          {"seconds", s.seconds}};
}

void PrintHandoverLive(const HandoverLiveSummary& summary, FILE* out) {
  std::fprintf(out, "%s\n", summary.BriefReport().c_str());
}

}  // namespace hoikit
