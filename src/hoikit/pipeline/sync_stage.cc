#include "hoikit/pipeline/sync_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/hands/sync_files.h"
#include "hoikit/pipeline/camera_choice.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"

namespace hoikit {

namespace fs = std::filesystem;

void SyncStageOptions::Check() const { sync.Check(); }

const std::string& SyncSummary::ReferenceCamera() const {
  return result.streams[result.reference].camera;
}

int SyncSummary::NumOutOfOrder() const {
  int n = 0;
  for (const StreamSync& s : result.streams) n += s.out_of_order;
  return n;
}

double SyncSummary::MaxMismatchS() const {
  double max_mismatch = 0.0;
  for (const StreamSync& s : result.streams) {
    max_mismatch = std::max(max_mismatch, s.max_mismatch);
  }
  return max_mismatch;
}

std::string SyncSummary::BriefReport() const {
  if (result.streams.empty()) return "Sync: no streams";
  int from_event = 0;
  for (const StreamSync& s : result.streams) from_event += s.offset_from_event;
  std::string out = fmt::format(
      "Sync: {} cameras, {} rows, reference {}, frame period {:.4f} s, tolerance "
      "{:.3f} s; largest mismatch {:.3f} ms, {} frames out of order; {} of {} offsets "
      "from a shared event{}",
      result.streams.size(), result.row_time.size(), ReferenceCamera(),
      result.frame_period, tolerance_s, 1e3 * MaxMismatchS(), NumOutOfOrder(), from_event,
      result.streams.size(),
      result.period_ambiguous ? " (offsets known modulo the frame period)" : "");
  if (truth) {
    out += fmt::format(
        ". Ground truth: offset error <= {:.3f} ms, {} of {} matched pairs wrong, true "
        "gap <= {:.3f} ms",
        1e3 * truth->max_offset_error_s, truth->wrong_matches, truth->matched_pairs,
        1e3 * truth->max_true_gap_s);
  }
  return out + ".";
}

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
  if (!camera_order.empty()) {
    for (const std::string& name : names) {
      if (std::find(camera_order.begin(), camera_order.end(), name) ==
          camera_order.end()) {
        ThrowBadInput("timestamps of camera '" + name + "', which the rig lacks",
                      {(dir / (name + ".csv")).string()},
                      "remove the file (left from another session?) or fix the rig");
      }
    }
  }
  std::vector<FrameTimes> streams;
  for (const std::string& name : names) {
    streams.push_back(ReadTimestampsCsv(dir / (name + ".csv"), name));
  }
  SyncOptions opts = options;
  if (!reference.empty()) {
    RequireKnownCamera(reference, names, "the cameras with timestamps",
                       "SyncStageOptions::reference");
    const auto it = std::find(names.begin(), names.end(), reference);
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

namespace {

SyncTruthErrors CompareWithTruth(const SyncResult& result, const MultiviewTruth& truth,
                                 const fs::path& session) {
  for (const StreamSync& stream : result.streams) {
    if (truth.cameras.count(stream.camera) == 0) {
      ThrowBadInput("camera '" + stream.camera +
                        "' has timestamps but is not in the "
                        "ground truth",
                    {(session / "ground_truth" / "cameras.csv").string()},
                    "remove timestamps/" + stream.camera +
                        ".csv if it is left from another session");
    }
  }
  const StreamSync& ref = result.streams[result.reference];
  const CameraTruth& ref_truth = truth.cameras.at(ref.camera);
  SyncTruthErrors out;
  for (std::size_t c = 0; c < result.streams.size(); ++c) {
    const CameraTruth& t = truth.cameras.at(result.streams[c].camera);
    const double error = result.streams[c].offset - (t.offset_s - ref_truth.offset_s);
    out.offset_error_s.push_back(error);
    out.max_offset_error_s = std::max(out.max_offset_error_s, std::abs(error));
    for (std::size_t row = 0; row < result.row_frames.size(); ++row) {
      const std::int64_t f = result.row_frames[row][c];
      const std::int64_t f_ref = result.row_frames[row][result.reference];
      if (f == kNoFrame || f_ref == kNoFrame) continue;
      const std::size_t k = f + t.first_true_frame;
      const std::size_t k_ref = f_ref + ref_truth.first_true_frame;
      if (k >= truth.true_time.size() || k_ref >= truth.true_time.size()) continue;
      const double gap = std::abs(truth.true_time[k] - truth.true_time[k_ref]);
      out.max_true_gap_s = std::max(out.max_true_gap_s, gap);
      out.wrong_matches += k != k_ref;
      ++out.matched_pairs;
    }
  }
  return out;
}

}  // namespace

SyncSummary SummariseSync(SyncResult result, const fs::path& session,
                          double tolerance_s) {
  SyncSummary summary;
  summary.result = std::move(result);
  summary.tolerance_s = tolerance_s;
  if (HasMultiviewTruth(session)) {
    summary.truth =
        CompareWithTruth(summary.result, ReadMultiviewTruth(session), session);
  }
  return summary;
}

SyncSummary SyncSession(const fs::path& session, const SyncStageOptions& options) {
  options.Check();
  std::vector<std::string> order;
  std::error_code error;
  if (fs::exists(session / "rig.yaml", error)) {
    order = ReadRigYaml(session / "rig.yaml").rig.Names();
  }
  const fs::path events_path =
      options.events.empty() ? session / "sync" / "events.csv" : options.events;
  SyncResult result =
      SynchroniseSession(session, order, options.reference, options.sync, events_path);
  // Against the truth before anything is written: a camera the truth lacks is an error.
  SyncSummary summary = SummariseSync(std::move(result), session, options.sync.tolerance);
  const fs::path out_dir = options.out.empty() ? session / "sync" : options.out;
  CreateOutputFolder(out_dir);
  WriteMatchesCsv(out_dir / "matches.csv", summary.result);
  WriteOffsetsCsv(out_dir / "offsets.csv", summary.result);
  summary.matches_csv = out_dir / "matches.csv";
  summary.offsets_csv = out_dir / "offsets.csv";
  return summary;
}

}  // namespace hoikit
