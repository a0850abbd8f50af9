#include "hoikit/report/handover_live_report.h"

#include "hoikit/hand/skeleton.h"
#include "hoikit/io/handover/results_jsonl.h"

namespace hoikit {

using nlohmann::json;

namespace {

json BoxJson(const PixelBox& b) { return {b.x0, b.y0, b.x1, b.y1}; }

}  // namespace

std::string HandoverLiveFrameJson(const HandoverLiveFrame& frame) {
  json out = json::parse(HandoverFrameToJson(frame.result));
  json hands = json::array(), objects = json::array();
  for (const HandObservation& h : frame.input.hands) {
    hands.push_back({{"side", std::string(HandSideName(h.side))},
                     {"score", h.score},
                     {"box", BoxJson(h.box)}});
  }
  for (const ObjectObservation& o : frame.input.objects) {
    objects.push_back({{"class", o.class_name}, {"score", o.score}, {"box", BoxJson(o.box)}});
  }
  out["hands"] = hands;
  out["objects"] = objects;
  out["latency_ms"] = frame.latency_ms;
  if (!frame.image.empty()) out["image"] = frame.image;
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
          {"latency_median_ms", s.latency_median_ms},
          {"latency_p95_ms", s.latency_p95_ms},
          {"frame_ms", s.frame_ms},
          {"seconds", s.seconds}};
}

void PrintHandoverLive(const HandoverLiveSummary& summary, FILE* out) {
  std::fprintf(out, "%s\n", summary.BriefReport().c_str());
}

}  // namespace hoikit
