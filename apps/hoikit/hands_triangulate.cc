// hoikit hands triangulate SESSION: synchronised 2D hand keypoints of every camera ->
// 3D keypoints in the rig frame, by RANSAC over view pairs with a validity flag per
// view (seed 003 C.2, Eq. 3), refined by weighted least squares; measured against the
// ground truth of a synthetic session when it has one.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/core/parallel.h"
#include "hoikit/multiview/hand_batch.h"
#include "hoikit/io/hands/hands3d_jsonl.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/multiview/evaluation.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"
#include "session_sync.h"

namespace hoikit::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct TriangulateArgs {
  std::string session, rig, keypoints, matches, out, method = "ransac", reference;
  double radius_px = 30.0, min_score = 0.05, tolerance = 0.017;
  bool scale_radius = false, no_adaptive = false, json = false;
  std::uint64_t seed = 0;
};

struct Streams {
  std::map<std::string, std::vector<KeypointFrame>> frames;
  long skipped_lines = 0;
  bool all_timed = true;
};

Streams ReadStreams(const fs::path& dir, const ViewSet& views) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    ThrowBadInput("no keypoints folder", {dir.string()},
                  "run hoikit hands detect or hands import first");
  }
  Streams streams;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".jsonl") continue;
    const std::string name = entry.path().stem().string();
    if (views.Find(name) < 0) {
      ThrowBadInput("keypoints for camera '" + name + "', which the rig lacks",
                    {entry.path().string()}, "rename the file or fix the rig");
    }
    KeypointFile stream = ReadKeypointsJsonl(entry.path());
    for (const LineIssue& issue : stream.skipped) {
      spdlog::warn("{}:{}: malformed line skipped: {}", entry.path().string(), issue.line,
                   issue.message);
    }
    streams.skipped_lines += static_cast<long>(stream.skipped.size());
    for (const bool timed : stream.has_time) streams.all_timed &= timed;
    streams.frames[name] = std::move(stream.frames);
  }
  if (streams.frames.empty()) ThrowBadInput("no .jsonl keypoint files", {dir.string()});
  return streams;
}

// Rows from the session's sync/matches.csv, its timestamps, the keypoints' own "t",
// or (last resort) equal frame numbers.
SyncMatches Synchronised(const TriangulateArgs& args, const fs::path& session,
                                 const ViewSet& views, const Streams& streams,
                                 std::string* how, json* sync_summary) {
  std::error_code error;
  const fs::path matches =
      args.matches.empty() ? session / "sync" / "matches.csv" : fs::path(args.matches);
  if (fs::exists(matches, error)) {
    *how = "matches " + matches.string();
    return ReadMatchesCsv(matches);
  }
  std::vector<std::string> order;
  for (const View& v : views.views) order.push_back(v.name);
  SyncOptions options;
  options.tolerance = args.tolerance;
  if (fs::is_directory(session / "timestamps", error)) {
    *how = "timestamps";
    const SyncResult result = SynchroniseSession(session, order, args.reference, options,
                                                 session / "sync" / "events.csv");
    *sync_summary = SyncJson(result, session, options);
    return ToMatches(result);
  }
  if (streams.all_timed) {
    *how = "keypoint times";
    std::vector<FrameTimes> times;
    for (const auto& [camera, frames] : streams.frames) {
      FrameTimes t;
      t.camera = camera;
      for (const KeypointFrame& f : frames) {
        t.frames.push_back(f.frame);
        t.t.push_back(f.t);
      }
      times.push_back(std::move(t));
    }
    const SyncResult result = Synchronise(std::move(times), {}, options);
    *sync_summary = SyncJson(result, session, options);
    return ToMatches(result);
  }
  *how = "frame numbers";
  SyncMatches out;
  std::vector<std::int64_t> all;
  for (const auto& [camera, frames] : streams.frames) {
    out.cameras.push_back(camera);
    for (const KeypointFrame& f : frames) all.push_back(f.frame);
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  for (const std::int64_t frame : all) {
    out.row_time.push_back(0.0);
    out.row_frames.push_back(std::vector<std::int64_t>(out.cameras.size(), frame));
  }
  return out;
}

int ReferenceColumn(const SyncMatches& matches) {
  for (std::size_t c = 0; c < matches.cameras.size(); ++c) {
    bool complete = true;
    for (const auto& row : matches.row_frames) complete &= row[c] != kNoFrame;
    if (complete) return static_cast<int>(c);
  }
  return 0;
}

TriangulationTruth TruthFor(const MultiviewTruth& truth, const ViewSet& views,
                            const SyncMatches& matches, int reference,
                            const HandBatch& batch) {
  std::map<std::string, int> column;
  for (std::size_t c = 0; c < matches.cameras.size(); ++c) column[matches.cameras[c]] = c;
  const CameraTruth& ref = truth.cameras.at(matches.cameras[reference]);
  TriangulationTruth out;
  for (std::size_t p = 0; p < batch.keys.size(); ++p) {
    const PointKey& key = batch.keys[p];
    const int s = key.side == HandSide::kLeft ? 0 : 1;
    const std::int64_t f_ref = matches.row_frames[key.row][reference];
    const std::int64_t k = f_ref + ref.first_true_frame;
    out.points.push_back(f_ref != kNoFrame && k >= 0 &&
                                 k < static_cast<std::int64_t>(truth.points.size())
                             ? std::optional(truth.points[k][s][key.keypoint])
                             : std::nullopt);
    for (const ViewObservation& o : batch.batch.Point(p)) {
      const std::string& camera = views.views[o.view].name;
      const CameraTruth& t = truth.cameras.at(camera);
      const std::int64_t f = matches.row_frames[key.row][column.at(camera)];
      const auto it = t.labels.find(f);
      out.gross.push_back(it != t.labels.end() &&
                          IsGross(it->second[s][key.keypoint]));
    }
  }
  return out;
}

int Triangulate(const TriangulateArgs& args) {
  const fs::path session = args.session;
  const fs::path rig_path = args.rig.empty() ? session / "rig.yaml" : fs::path(args.rig);
  const RigFile rig = ReadRigYaml(rig_path);
  if (rig.rig.cameras.size() > static_cast<std::size_t>(kMaxViewsPerPoint)) {
    ThrowBadInput("the rig has more than 64 cameras", {rig_path.string()});
  }
  const ViewSet views = ViewSet::FromRig(rig.rig);
  const Streams streams = ReadStreams(
      args.keypoints.empty() ? session / "keypoints" : fs::path(args.keypoints), views);
  std::string how;
  json sync_summary;
  const SyncMatches matches =
      Synchronised(args, session, views, streams, &how, &sync_summary);
  const int reference = ReferenceColumn(matches);

  HandBatchOptions batch_options;
  batch_options.min_score = args.min_score;
  const HandBatch batch =
      BuildHandBatch(views, streams.frames, matches, batch_options);

  BatchTriangulationOptions options;
  if (!ParseRobustMethod(args.method, &options.point.method)) {
    ThrowUsage("--method " + args.method + ": use ransac or subset");
  }
  options.point.inlier_radius_px = args.radius_px;
  if (args.scale_radius) {
    // Seed 003's 30 px are for TACO's 4096-pixel-wide images.
    std::vector<int> widths;
    for (const View& v : views.views)
      widths.push_back(std::max(v.camera.width, v.camera.height));
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    options.point.inlier_radius_px *= widths[widths.size() / 2] / 4096.0;
  }
  options.adaptive.enabled = !args.no_adaptive;
  options.seed = args.seed;
  const BatchTriangulation result = TriangulateBatch(views, batch.batch, options);
  const BatchTriangulationSummary& s = result.summary;

  const fs::path out =
      args.out.empty() ? session / "hands" / "keypoints3d.jsonl" : fs::path(args.out);
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  WriteHands3dJsonl(
      out, Hands3dLines(views, matches, reference, batch, result));

  const int threads = NumThreads();
  const double rate = s.seconds > 0.0 ? s.num_points / s.seconds : 0.0;
  json summary = {{"method", args.method},
                  {"sync", how},
                  {"rows", matches.row_time.size()},
                  {"points", s.num_points},
                  {"triangulated", s.num_ok},
                  {"missing", s.num_points - s.num_ok},
                  {"too_few_views", s.num_too_few_views},
                  {"no_consensus", s.num_no_consensus},
                  {"observations", s.num_observations},
                  {"valid_observations", s.num_valid_observations},
                  {"valid_fraction", s.num_observations > 0
                                         ? static_cast<double>(s.num_valid_observations) /
                                               s.num_observations
                                         : 0.0},
                  {"inlier_radius_px", options.point.inlier_radius_px},
                  {"skipped_lines", streams.skipped_lines},
                  {"seconds", s.seconds},
                  {"threads", threads},
                  {"keypoints_per_s", rate},
                  {"keypoints_per_s_per_thread", rate / threads},
                  {"out", out.string()}};
  json noise = json::object(), radius = json::object();
  for (int v = 0; v < views.size(); ++v) {
    noise[views.views[v].name] = s.noise_sigma_px[v];
    radius[views.views[v].name] = s.radius_px[v];
  }
  summary["noise_sigma_px"] = noise;
  summary["radius_px"] = radius;
  if (!sync_summary.is_null()) summary["sync_summary"] = sync_summary;
  if (HasMultiviewTruth(session)) {
    const MultiviewTruth truth = ReadMultiviewTruth(session);
    const TriangulationEvaluation e = EvaluateTriangulation(
        views, batch.batch, result, TruthFor(truth, views, matches, reference, batch),
        options.point.refinement);
    summary["mpjpe_mm"] = e.mpjpe_mm;
    summary["oracle_mpjpe_mm"] = e.oracle_mpjpe_mm;
    summary["mpjpe_over_oracle"] =
        e.oracle_mpjpe_mm > 0 ? e.mpjpe_mm / e.oracle_mpjpe_mm : 0.0;
    summary["outlier_rejection"] = e.outlier_rejection;
    summary["false_rejection"] = e.false_rejection;
    summary["evaluated_points"] = e.num_points;
    summary["missing_with_truth"] = e.num_missing;
    summary["gross_observations"] = e.num_gross;
    summary["good_observations"] = e.num_good;
  }
  if (args.json) {
    std::printf("%s\n", summary.dump(2).c_str());
    return 0;
  }
  std::printf(
      "%d of %d points triangulated (%s, sync by %s), %.1f %% of %ld views valid\n",
      s.num_ok, s.num_points, args.method.c_str(), how.c_str(),
      100.0 * summary["valid_fraction"].get<double>(), s.num_observations);
  std::printf("%.0f keypoints/s on %d threads\n", rate, threads);
  if (summary.contains("mpjpe_mm")) {
    std::printf(
        "MPJPE %.3f mm (oracle %.3f mm), outliers rejected %.1f %%, good views "
        "rejected %.2f %%\n",
        summary["mpjpe_mm"].get<double>(), summary["oracle_mpjpe_mm"].get<double>(),
        100.0 * summary["outlier_rejection"].get<double>(),
        100.0 * summary["false_rejection"].get<double>());
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

void AddHandsTriangulate(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "triangulate", "3D hand keypoints from synchronised 2D keypoints (RANSAC)");
  auto args = std::make_shared<TriangulateArgs>();
  sub->add_option("session", args->session,
                  "Session folder: rig.yaml, keypoints/<camera>.jsonl, timestamps/")
      ->required();
  sub->add_option("--rig", args->rig, "Rig YAML (default: SESSION/rig.yaml)");
  sub->add_option("--keypoints", args->keypoints,
                  "Keypoint folder (default: SESSION/keypoints)");
  sub->add_option("--matches", args->matches,
                  "Sync matches CSV (default: SESSION/sync/matches.csv)");
  sub->add_option("--out", args->out,
                  "Output (default: SESSION/hands/keypoints3d.jsonl)");
  sub->add_option("--method", args->method, "ransac (seed 003) or subset (aniposelib)")
      ->capture_default_str();
  sub->add_option("--radius-px", args->radius_px, "RANSAC inlier radius, pixels")
      ->capture_default_str();
  sub->add_flag("--scale-radius", args->scale_radius,
                "Scale the radius from TACO's 4096-pixel images to the rig's");
  sub->add_flag("--no-adaptive", args->no_adaptive,
                "Skip the noise-adaptive second pass (seed 003's fixed radius only)");
  sub->add_option("--min-score", args->min_score, "Ignore keypoints scored below this")
      ->capture_default_str();
  sub->add_option("--tolerance", args->tolerance, "Sync tolerance when syncing here, s")
      ->capture_default_str();
  sub->add_option("--reference", args->reference, "Sync reference camera");
  sub->add_option("--seed", args->seed, "Seed of the RANSAC pair order");
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Triangulate(*args); }; });
}

}  // namespace hoikit::cli
