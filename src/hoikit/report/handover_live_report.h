// What `hoikit handover --video | --images | --camera` prints (docs/handover.md "Live
// input").
//
// One JSON line per frame: the session run's line (io/handover/results_jsonl.h: "frame",
// "t", the gate with its reasons, the pose, the state, ...) with "sequence": "live" and
//   "hands": [{"side", "score", "box": [x0, y0, x1, y1]}],
//   "objects": [{"class", "score", "box": [x0, y0, x1, y1]}]   (pixels),
//   "latency_ms": grab → state known, "image": the file, for an image folder.
// The summary (HandoverLiveJson, or a paragraph on stderr): frames, detections per
// class, gated frames, box model runs, poses, latency median and 95th percentile.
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
