#include "hoikit/report/sync_report.h"

#include "hoikit/core/logging.h"

namespace hoikit {

nlohmann::json SyncJson(const SyncSummary& summary) {
  using nlohmann::json;
  const SyncResult& result = summary.result;
  json out;
  out["tolerance_s"] = summary.tolerance_s;
  out["reference"] = summary.ReferenceCamera();
  out["rows"] = result.row_time.size();
  out["frame_period_s"] = result.frame_period;
  out["period_ambiguous"] = result.period_ambiguous;
  json cameras = json::array();
  for (const StreamSync& s : result.streams) {
    cameras.push_back({{"camera", s.camera},
                       {"offset_s", s.offset},
                       {"from_event", s.offset_from_event},
                       {"frames", s.num_frames},
                       {"matched", s.matched},
                       {"dropped", s.dropped},
                       {"missing", s.missing},
                       {"out_of_order", s.out_of_order},
                       {"max_mismatch_ms", 1e3 * s.max_mismatch},
                       {"mean_mismatch_ms", 1e3 * s.mean_mismatch}});
  }
  out["out_of_order"] = summary.NumOutOfOrder();
  out["max_mismatch_ms"] = 1e3 * summary.MaxMismatchS();
  if (summary.truth) {
    const SyncTruthErrors& t = *summary.truth;
    for (std::size_t c = 0; c < t.offset_error_s.size(); ++c) {
      cameras[c]["offset_error_ms"] = 1e3 * t.offset_error_s[c];
    }
    out["truth"] = {
        {"max_offset_error_ms", 1e3 * t.max_offset_error_s},
        {"max_offset_error_periods", t.max_offset_error_s / result.frame_period},
        {"max_true_gap_ms", 1e3 * t.max_true_gap_s},
        {"matched_pairs", t.matched_pairs},
        {"wrong_matches", t.wrong_matches}};
  }
  out["cameras"] = std::move(cameras);
  return out;
}

void PrintSync(const SyncSummary& summary, FILE* out) {
  const SyncResult& result = summary.result;
  std::fprintf(out, "%zu rows, reference %s, frame period %.4f s, tolerance %.3f s\n",
               result.row_time.size(), summary.ReferenceCamera().c_str(),
               result.frame_period, summary.tolerance_s);
  std::fprintf(out, "%-10s %11s %7s %7s %7s %7s %9s %9s\n", "camera", "offset_ms",
               "frames", "matched", "dropped", "missing", "max_ms", "mean_ms");
  for (const StreamSync& s : result.streams) {
    std::fprintf(out, "%-10s %11.3f %7d %7d %7d %7d %9.3f %9.3f\n", s.camera.c_str(),
                 1e3 * s.offset, s.num_frames, s.matched, s.dropped, s.missing,
                 1e3 * s.max_mismatch, 1e3 * s.mean_mismatch);
  }
  if (summary.truth) {
    const SyncTruthErrors& t = *summary.truth;
    std::fprintf(
        out, "ground truth: offset error <= %.3f ms (%.4f periods), %ld wrong matches\n",
        1e3 * t.max_offset_error_s, t.max_offset_error_s / result.frame_period,
        t.wrong_matches);
  }
  std::fprintf(out, "wrote %s\n", summary.matches_csv.c_str());
}

void LogSyncWarnings(const SyncSummary& summary) {
  for (const StreamSync& s : summary.result.streams) {
    if (s.out_of_order > 0) {
      spdlog::warn("{}: {} frames out of timestamp order (sorted)", s.camera,
                   s.out_of_order);
    }
  }
  if (summary.result.period_ambiguous) {
    spdlog::warn("no shared event: offsets are known only modulo the frame period");
  }
}

}  // namespace hoikit
