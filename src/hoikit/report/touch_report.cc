#include "hoikit/report/touch_report.h"

#include "hoikit/report/range_report.h"

namespace hoikit {

using nlohmann::json;

json TouchFrameJson(const TouchFrame& frame, const std::string& ranging_model) {
  json out = RangedFrameJson(frame.ranged, ranging_model);
  out["latency_ms"] = frame.latency_ms;
  out["detect_ms"] = frame.detect_ms;
  out["palm_detector"] = frame.ran_palm_detector;
  if (!frame.image.empty()) out["image"] = frame.image;
  return out;
}

json TouchSummaryJson(const TouchStageSummary& s) {
  return {{"source", s.source},
          {"model", s.model},
          {"ranging_model", s.ranging_model},
          {"frames", s.frames},
          {"frames_with_hand", s.frames_with_hand},
          {"ranged", s.ranged},
          {"skipped", s.skipped},
          {"palm_detector_runs", s.palm_detector_runs},
          {"landmark_runs", s.landmark_runs},
          {"latency_median_ms", s.latency_median_ms},
          {"latency_p95_ms", s.latency_p95_ms},
          {"latency_max_ms", s.latency_max_ms},
          {"frame_ms", s.frame_ms},
          {"stage_ms",
           {{"wait", s.wait_ms},
            {"detect", s.detect_ms},
            {"range", s.range_ms},
            {"output", s.output_ms}}},
          {"seconds", s.seconds}};
}

void PrintTouch(const TouchStageSummary& summary, FILE* out) {
  std::fprintf(out, "%s\n", summary.BriefReport().c_str());
}

}  // namespace hoikit
