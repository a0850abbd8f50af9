#include "session_sync.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "hoikit/core/error.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"

namespace hoikit::cli {

namespace fs = std::filesystem;

SyncResult SynchroniseSession(const fs::path& session,
                              const std::vector<std::string>& camera_order,
                              const std::string& reference, const SyncOptions& options,
                              const fs::path& events_path) {
  const fs::path dir = session / "timestamps";
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    ThrowBadInput("no timestamps folder", {dir.string()},
                  "write timestamps/<camera>.csv (frame,timestamp) per camera");
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    const auto ia = std::find(camera_order.begin(), camera_order.end(), a);
    const auto ib = std::find(camera_order.begin(), camera_order.end(), b);
    return ia != ib ? ia < ib : a < b;
  });
  if (names.empty()) ThrowBadInput("no timestamp files", {dir.string()});
  std::vector<FrameTimes> streams;
  for (const std::string& name : names) {
    streams.push_back(ReadTimestampsCsv(dir / (name + ".csv"), name));
  }
  SyncOptions opts = options;
  if (!reference.empty()) {
    const auto it = std::find(names.begin(), names.end(), reference);
    if (it == names.end()) {
      ThrowUsage("reference camera '" + reference + "' has no timestamps");
    }
    opts.reference = static_cast<int>(it - names.begin());
  }
  std::vector<std::optional<double>> events;
  if (!events_path.empty() && fs::exists(events_path, error)) {
    const std::map<std::string, double> by_camera = ReadEventsCsv(events_path);
    for (const std::string& name : names) {
      const auto it = by_camera.find(name);
      events.push_back(it == by_camera.end() ? std::nullopt : std::optional(it->second));
    }
  }
  return Synchronise(std::move(streams), events, opts);
}

nlohmann::json SyncJson(const SyncResult& result, const fs::path& session,
                        const SyncOptions& options) {
  using nlohmann::json;
  json out;
  out["tolerance_s"] = options.tolerance;
  out["reference"] = result.streams[result.reference].camera;
  out["rows"] = result.row_time.size();
  out["frame_period_s"] = result.frame_period;
  out["period_ambiguous"] = result.period_ambiguous;
  int out_of_order = 0;
  double max_mismatch = 0.0;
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
    out_of_order += s.out_of_order;
    max_mismatch = std::max(max_mismatch, s.max_mismatch);
  }
  out["out_of_order"] = out_of_order;
  out["max_mismatch_ms"] = 1e3 * max_mismatch;
  if (HasMultiviewTruth(session)) {
    const MultiviewTruth truth = ReadMultiviewTruth(session);
    const StreamSync& ref = result.streams[result.reference];
    const CameraTruth& ref_truth = truth.cameras.at(ref.camera);
    double max_error = 0.0, max_gap = 0.0;
    long wrong = 0, pairs = 0;
    for (std::size_t c = 0; c < result.streams.size(); ++c) {
      const CameraTruth& t = truth.cameras.at(result.streams[c].camera);
      const double error = result.streams[c].offset - (t.offset_s - ref_truth.offset_s);
      cameras[c]["offset_error_ms"] = 1e3 * error;
      max_error = std::max(max_error, std::abs(error));
      for (std::size_t row = 0; row < result.row_frames.size(); ++row) {
        const std::int64_t f = result.row_frames[row][c];
        const std::int64_t f_ref = result.row_frames[row][result.reference];
        if (f == kNoFrame || f_ref == kNoFrame) continue;
        const std::size_t k = f + t.first_true_frame;
        const std::size_t k_ref = f_ref + ref_truth.first_true_frame;
        if (k >= truth.true_time.size() || k_ref >= truth.true_time.size()) continue;
        const double gap = std::abs(truth.true_time[k] - truth.true_time[k_ref]);
        max_gap = std::max(max_gap, gap);
        wrong += k != k_ref;
        ++pairs;
      }
    }
    out["truth"] = {{"max_offset_error_ms", 1e3 * max_error},
                    {"max_offset_error_periods", max_error / result.frame_period},
                    {"max_true_gap_ms", 1e3 * max_gap},
                    {"matched_pairs", pairs},
                    {"wrong_matches", wrong}};
  }
  out["cameras"] = std::move(cameras);
  return out;
}

}  // namespace hoikit::cli
