#include "hoikit/io/handover/results_jsonl.h"

#include <numbers>

#include "hoikit/io/handover/json_fields.h"

namespace hoikit {

using nlohmann::json;

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

json Optional3(const std::optional<Eigen::Vector3d>& v) {
  return v ? Vector3Json(*v) : json();
}

// [near, median, far] of a depth summary, metres; null when it has no depth.
json DepthJson(const DepthSummary& d) {
  return d.ok ? json::array({d.near_m, d.median_m, d.far_m}) : json();
}

json EventJson(const HandoverEvent& e) {
  json j = {{"event", e.kind}};
  if (e.kind == "state") {
    j["from"] = std::string(HandoverStateName(e.from));
    j["to"] = std::string(HandoverStateName(e.to));
    j["after_s"] = e.duration_s;
  } else {
    j["track"] = e.track;
  }
  return j;
}

json PoseJsonOf(const ObjectPoseRecord& r) {
  const KeypointPose& p = r.pose;
  json j = {{"track", r.track},
            {"class", r.class_name},
            {"status", std::string(KeypointPoseStatusName(p.status))},
            {"message", p.message}};
  json rejected = json::array();
  for (const RejectedKeypoint& k : p.rejected) {
    rejected.push_back({{"keypoint", k.index},
                        {"reason", std::string(KeypointRejectionName(k.reason))},
                        {"residual_px", k.residual_px}});
  }
  j["rejected"] = std::move(rejected);
  if (!p.ok()) return j;
  j["cam_from_object"] = PoseJson(p.cam_from_object);
  j["rotation_sigma_deg"] = p.rotation_sigma_rad * kDegrees;
  j["translation_sigma_mm"] = p.translation_sigma_m * 1e3;
  j["rms_px"] = p.rms_px;
  j["used"] = p.used;
  j["planar"] = p.planar;
  j["ambiguous"] = p.ambiguous;
  j["alternative"] = p.alternative ? PoseJson(*p.alternative) : json();
  return j;
}

}  // namespace

std::string HandoverFrameToJson(const HandoverFrameResult& r) {
  json j = {{"sequence", r.sequence},
            {"frame", r.frame},
            {"t", r.t},
            {"state", std::string(HandoverStateName(r.step.state))},
            {"state_duration_s", r.step.state_duration_s}};
  json gate = {{"decision", std::string(GateDecisionName(r.gate.decision))},
               {"track", r.gate.track},
               {"box", r.gated_box ? BoxJson(*r.gated_box) : json()},
               {"reasons", r.gate.reasons}};
  json pairs = json::array();
  for (const PairCues& c : r.gate.pairs) {
    pairs.push_back(
        {{"track", c.track},
         {"class", c.object >= 0 && c.object < static_cast<int>(r.object_classes.size())
                       ? r.object_classes[c.object]
                       : std::string()},
         {"overlap", c.overlap},
         {"overlap_frames", c.overlap_frames},
         {"depth_gap_m", c.depth_gap_m ? json(*c.depth_gap_m) : json()},
         {"depth_note", c.depth_note},
         {"depth_held", c.depth_held},
         {"hand_depth_m", DepthJson(c.hand_depth)},
         {"object_depth_m", DepthJson(c.object_depth)},
         {"keypoints_in_reach", c.keypoints_in_reach},
         {"overlap_ok", c.overlap_ok},
         {"depth_ok", c.depth_ok},
         {"geometry_ok", c.geometry_ok},
         {"on", c.on}});
  }
  gate["pairs"] = std::move(pairs);
  j["gate"] = std::move(gate);
  j["object_pose"] = r.pose ? PoseJsonOf(*r.pose) : json();
  j["object_pose_skipped"] = r.pose_skipped;
  j["palm_in_cam_m"] = Optional3(r.palm_in_cam);
  j["held_object_in_cam_m"] = Optional3(r.held_object_in_cam);
  j["hand_object_distance_m"] =
      r.hand_object_distance_m ? json(*r.hand_object_distance_m) : json();
  j["object_speed_mps"] = r.step.object_speed_mps ? json(*r.step.object_speed_mps) : json();
  j["depth"] = {{"status", r.depth_status}, {"message", r.depth_message}};
  json events = json::array();
  for (const HandoverEvent& e : r.step.events) events.push_back(EventJson(e));
  j["events"] = std::move(events);
  return j.dump();
}

std::string HandoverEventToJson(const std::string& sequence, const HandoverEvent& event) {
  json j = {{"sequence", sequence}, {"frame", event.frame}, {"t", event.t}};
  j.update(EventJson(event));
  return j.dump();
}

}  // namespace hoikit
