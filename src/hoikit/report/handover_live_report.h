// What `hoikit handover --video | --images | --camera` prints (docs/handover.md "Live
// input").
//
// One JSON line per frame: the session run's line (io/handover/results_jsonl.h: "frame",
// "t", the gate with its reasons, the pose, the state, ...) with "sequence": "live" and
//   "hands": [{"side", "score", "box": [x0, y0, x1, y1]}],
//   "objects": [{"class", "score", "box": [x0, y0, x1, y1]}]   (pixels; with depth also
//               "depth_m": the box's median depth, metres, or null),
//   "latency_ms": grab → state known, "image": the file, for an image folder,
//   "hand_network" (--hand-network, on gated frames): {"hand": index into hands, "side",
//     "type": "mano" | "keypoints"; MANO: "global_rotation" [3], "hand_pose" [45]
//     (axis-angles, radians, MANO's joint order), "shape" [S], "hand_mean": "flat" |
//     "added", "translation_m" [3]; "frame": "camera" | "wrist" and "keypoints_m"
//     [21 x [x, y, z]] (hoikit's order, metres); 2D keypoints: "keypoints_px"
//     [21 x [x, y]]}.
// The summary (HandoverLiveJson, or a paragraph on stderr): frames, detections per
// class, gated frames, box model runs, poses, depth frames ok / missing / bad, hand
// network runs and failures, latency median and 95th percentile.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/pipeline/handover_live_stage.h"

namespace hoikit {

std::string HandoverLiveFrameJson(const HandoverLiveFrame& frame);
nlohmann::json HandoverLiveJson(const HandoverLiveSummary& summary);
void PrintHandoverLive(const HandoverLiveSummary& summary, FILE* out);

}  // namespace hoikit
