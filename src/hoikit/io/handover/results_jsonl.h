// What `hoikit handover` writes per frame, JSON lines (docs/handover.md "Handover
// results"): OUT/<seq>.jsonl with one object per frame,
//
//   {"sequence": "seq000", "frame": 12, "t": 0.400, "state": "grasp",
//    "state_duration_s": 0.53,
//    "gate": {"decision": "hand_object", "track": 3, "box": [x0, y0, x1, y1] | null,
//             "reasons": ["cup#3: ..."],
//             "pairs": [{"track": 3, "class": "cup", "overlap": 0.42,
//                        "overlap_frames": 12, "depth_gap_m": 0.0, "depth_note": "",
//                        "depth_held": false, "hand_depth_m": [near, median, far],
//                        "object_depth_m": [near, median, far],
//                        "keypoints_in_reach": 6, "overlap_ok": true, "depth_ok": true,
//                        "geometry_ok": true, "on": true}]},
//    "object_pose": {"track": 3, "class": "cup", "status": "ok", "message": "",
//                    "cam_from_object": [[...] x 4], "rotation_sigma_deg": 2.1,
//                    "translation_sigma_mm": 6.3, "rms_px": 1.4, "used": [0, 1, ...],
//                    "rejected": [{"keypoint": 4, "reason": "inconsistent",
//                                  "residual_px": 38.2}],
//                    "planar": false, "ambiguous": false, "alternative": null} | null,
//    "object_pose_skipped": "" | why the gated object has no pose,
//    "palm_in_cam_m": [x, y, z] | null, "held_object_in_cam_m": [x, y, z] | null,
//    "hand_object_distance_m": 0.08 | null, "object_speed_mps": 0.01 | null,
//    "depth": {"status": "ok" | "none" | "missing" | "bad", "message": ""},
//    "events": [{"event": "state", "from": "approach", "to": "grasp", "after_s": 1.2},
//               {"event": "gate_on", "track": 3}]}
//
// and OUT/<seq>_events.jsonl, the events alone with their sequence, frame and time.
// Metres, seconds; σ in degrees and millimetres as their names say.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/interaction/handover_tracker.h"
#include "hoikit/interaction/proximity_gate.h"
#include "hoikit/object_pose/keypoint_pose.h"

namespace hoikit {

struct ObjectPoseRecord {
  int track = -1;
  std::string class_name;
  KeypointPose pose;
};

struct HandoverFrameResult {
  std::string sequence;
  std::int64_t frame = 0;
  double t = 0.0;
  GateResult gate;
  std::optional<PixelBox> gated_box;        // the gated object's (last) box
  std::vector<std::string> object_classes;  // the frame's objects, by index
  HandoverStep step;
  std::optional<ObjectPoseRecord> pose;
  std::string pose_skipped;  // gated without a pose: why
  std::optional<Eigen::Vector3d> palm_in_cam;
  std::optional<Eigen::Vector3d> held_object_in_cam;
  std::optional<double> hand_object_distance_m;
  std::string depth_status = "none";  // ok, none (no depth for the sequence), missing, bad
  std::string depth_message;
};

std::string HandoverFrameToJson(const HandoverFrameResult& result);
std::string HandoverEventToJson(const std::string& sequence, const HandoverEvent& event);

}  // namespace hoikit
