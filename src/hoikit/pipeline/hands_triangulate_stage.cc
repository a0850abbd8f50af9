#include "hoikit/pipeline/hands_triangulate_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/hands/hands3d_jsonl.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/hands/sync_files.h"
#include "hoikit/pipeline/camera_choice.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

struct Streams {
  std::map<std::string, std::vector<KeypointFrame>> frames;
  std::vector<SkippedKeypointLine> skipped;
  bool all_timed = true;
};

Streams ReadStreams(const fs::path& dir, const ViewSet& views,
                    const HandsTriangulateCallbacks& callbacks) {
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
      streams.skipped.push_back({entry.path(), issue});
      if (callbacks.on_skipped_line) callbacks.on_skipped_line(streams.skipped.back());
    }
    for (const bool timed : stream.has_time) streams.all_timed &= timed;
    streams.frames[name] = std::move(stream.frames);
  }
  if (streams.frames.empty()) ThrowBadInput("no .jsonl keypoint files", {dir.string()});
  return streams;
}

// The four sources of rows, in the order of the header.
SyncMatches Synchronised(const HandsTriangulateOptions& options, const fs::path& session,
                         const ViewSet& views, const Streams& streams,
                         HandsTriangulateSummary* summary) {
  std::error_code error;
  const fs::path matches =
      options.matches.empty() ? session / "sync" / "matches.csv" : options.matches;
  if (fs::exists(matches, error)) {
    summary->sync_source = "matches " + matches.string();
    return ReadMatchesCsv(matches);
  }
  std::vector<std::string> order;
  for (const View& v : views.views) order.push_back(v.name);
  SyncOptions sync;
  sync.tolerance = options.sync.tolerance;
  if (fs::is_directory(session / "timestamps", error)) {
    summary->sync_source = "timestamps";
    SyncResult result = SynchroniseSession(session, order, options.reference, sync,
                                           session / "sync" / "events.csv");
    const SyncMatches rows = ToMatches(result);
    summary->sync = SummariseSync(std::move(result), session, sync.tolerance);
    return rows;
  }
  if (streams.all_timed) {
    summary->sync_source = "keypoint times";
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
    SyncResult result = Synchronise(std::move(times), {}, sync);
    const SyncMatches rows = ToMatches(result);
    summary->sync = SummariseSync(std::move(result), session, sync.tolerance);
    return rows;
  }
  summary->sync_source = "frame numbers";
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

// The first camera with a frame in every row names the rows.
int ReferenceColumn(const SyncMatches& matches) {
  for (std::size_t c = 0; c < matches.cameras.size(); ++c) {
    bool complete = true;
    for (const auto& row : matches.row_frames) complete &= row[c] != kNoFrame;
    if (complete) return static_cast<int>(c);
  }
  return 0;
}

// The true point of every batch point (through the reference camera's first true
// frame) and whether each observation is a labelled gross error.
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
      out.gross.push_back(it != t.labels.end() && IsGross(it->second[s][key.keypoint]));
    }
  }
  return out;
}

// A run that triangulates no point at all is bad input, not an empty success: says
// why with the counts, before anything is written.
void RequireSomePoint(const BatchTriangulationSummary& s,
                      const HandsTriangulateSummary& summary, const fs::path& keypoints) {
  if (s.num_ok > 0) return;
  const std::string synced =
      fmt::format("{} rows synchronised by {}", summary.rows, summary.sync_source);
  if (summary.rows == 0) {
    ThrowBadInput("nothing to triangulate: " + synced, {keypoints.string()},
                  "the cameras' frames never matched: check the timestamps and the "
                  "synchronisation tolerance");
  }
  if (s.num_points == 0) {
    ThrowBadInput("nothing to triangulate: no hand keypoint in the " + synced,
                  {keypoints.string()},
                  "are the keypoint files empty, or every score below the minimum?");
  }
  ThrowBadInput(fmt::format("no point triangulated: of {} hand keypoints in the {}, {} "
                            "had fewer than two views and {} no consensus of two views",
                            s.num_points, synced, s.num_too_few_views, s.num_no_consensus),
                {keypoints.string()},
                "a point needs its keypoint in at least two cameras of one row that agree "
                "(check the synchronisation, the rig and the inlier radius)");
}

}  // namespace

void HandsTriangulateOptions::Check() const {
  triangulation.Check();
  if (smooth) smoothing.Check();
}

double HandsTriangulateSummary::ValidFraction() const {
  const BatchTriangulationSummary& s = triangulation;
  return s.num_observations > 0
             ? static_cast<double>(s.num_valid_observations) / s.num_observations
             : 0.0;
}

double HandsTriangulateSummary::KeypointsPerSecond() const {
  const BatchTriangulationSummary& s = triangulation;
  return s.seconds > 0.0 ? s.num_points / s.seconds : 0.0;
}

std::string HandsTriangulateSummary::BriefReport() const {
  const BatchTriangulationSummary& s = triangulation;
  std::string out = fmt::format(
      "Hands triangulate ({}): {} cameras, {} rows synchronised by {}; {} of {} points "
      "triangulated ({} too few views, {} no consensus), {:.1f} % of {} views valid; "
      "{:.0f} keypoints/s on {} threads",
      ToString(method), cameras.size(), rows, sync_source, s.num_ok, s.num_points,
      s.num_too_few_views, s.num_no_consensus, 100.0 * ValidFraction(),
      s.num_observations, KeypointsPerSecond(), threads);
  if (evaluation) {
    out += fmt::format(
        ". Ground truth: MPJPE {:.3f} mm (oracle {:.3f} mm) over {} points, outliers "
        "rejected {:.1f} %, good views rejected {:.2f} %",
        evaluation->mpjpe_mm, evaluation->oracle_mpjpe_mm, evaluation->num_points,
        100.0 * evaluation->outlier_rejection, 100.0 * evaluation->false_rejection);
  }
  if (smooth) {
    out += fmt::format(
        ". Smoothed {} hand frames in {} segments at {:.0f} frames/s: {} points refined, "
        "{} filled, {} missing, {} frames skipped",
        smooth->hand_frames, smooth->segments, smooth->FramesPerSecond(),
        smooth->measured_points, smooth->filled_points, smooth->missing_points,
        smooth->skipped_frames);
  }
  if (smooth_evaluation) {
    out += fmt::format("; smoothed MPJPE {:.3f} mm (oracle {:.3f} mm), filled {:.3f} mm",
                       smooth_evaluation->refined.mpjpe_mm,
                       smooth_evaluation->refined.oracle_mpjpe_mm,
                       smooth_evaluation->filled_mpjpe_mm);
  }
  return out + ".";
}

TriangulatedHandSession TriangulateHandSessionInMemory(
    const fs::path& session, const HandsTriangulateOptions& options,
    const HandsTriangulateCallbacks& callbacks) {
  options.Check();
  const fs::path rig_path = options.rig.empty() ? session / "rig.yaml" : options.rig;
  const RigFile rig = ReadRigYaml(rig_path);
  if (rig.rig.cameras.size() > static_cast<std::size_t>(kMaxViewsPerPoint)) {
    ThrowBadInput("the rig has more than 64 cameras", {rig_path.string()});
  }
  if (!options.reference.empty()) {
    RequireKnownCamera(options.reference, rig.rig.Names(), "the rig's cameras",
                       "HandsTriangulateOptions::reference");
  }
  TriangulatedHandSession t;
  t.views = ViewSet::FromRig(rig.rig);
  const ViewSet& views = t.views;
  Streams streams =
      ReadStreams(options.keypoints.empty() ? session / "keypoints" : options.keypoints,
                  views, callbacks);
  HandsTriangulateSummary& summary = t.summary;
  summary.method = options.triangulation.point.method;
  summary.skipped_lines = std::move(streams.skipped);
  for (const View& v : views.views) summary.cameras.push_back(v.name);
  t.matches = Synchronised(options, session, views, streams, &summary);
  const SyncMatches& matches = t.matches;
  summary.rows = matches.row_time.size();
  t.reference = ReferenceColumn(matches);
  t.batch = BuildHandBatch(views, streams.frames, matches, options.batch);
  const HandBatch& batch = t.batch;

  BatchTriangulationOptions triangulation = options.triangulation;
  if (options.scale_radius) {
    std::vector<int> widths;
    for (const View& v : views.views)
      widths.push_back(std::max(v.camera.width, v.camera.height));
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    triangulation.point.inlier_radius_px *= widths[widths.size() / 2] / 4096.0;
  }
  t.result = TriangulateBatch(views, batch.batch, triangulation);
  const BatchTriangulation& result = t.result;
  RequireSomePoint(result.summary, summary,
                   options.keypoints.empty() ? session / "keypoints" : options.keypoints);
  summary.triangulation = result.summary;
  summary.inlier_radius_px = triangulation.point.inlier_radius_px;
  summary.threads = NumThreads();

  std::optional<SmoothTriangulation>& smooth = t.smooth;
  if (options.smooth) {
    summary.smoothing =
        options.anipose_formulation
            ? AniposeLikeOptions(batch, matches.row_time, result, options.anipose)
            : options.smoothing;
    summary.anipose_formulation = options.anipose_formulation;
    smooth =
        SmoothTriangulate(views, batch, matches.row_time, result, *summary.smoothing);
    summary.smooth = smooth->summary;
    for (std::size_t i = 0; i < smooth->tracks.size(); ++i) {
      summary.edge_length_m.push_back({smooth->tracks[i].side, smooth->edge_length_m[i]});
    }
  }

  if (HasMultiviewTruth(session)) {
    const MultiviewTruth truth = ReadMultiviewTruth(session);
    const TriangulationTruth point_truth =
        TruthFor(truth, views, matches, t.reference, batch);
    summary.evaluation = EvaluateTriangulation(views, batch.batch, result, point_truth,
                                               triangulation.point.refinement);
    if (smooth) {
      summary.smooth_evaluation = EvaluateSmoothTriangulation(
          views, batch, *smooth, point_truth, triangulation.point.refinement,
          summary.smoothing->palm_edges);
    }
  }
  return t;
}

HandsTriangulateSummary TriangulateHandSession(
    const fs::path& session, const HandsTriangulateOptions& options,
    const HandsTriangulateCallbacks& callbacks) {
  TriangulatedHandSession t = TriangulateHandSessionInMemory(session, options, callbacks);
  HandsTriangulateSummary summary = std::move(t.summary);
  summary.out =
      options.out.empty() ? session / "hands" / "keypoints3d.jsonl" : options.out;
  if (summary.out.has_parent_path()) fs::create_directories(summary.out.parent_path());
  WriteHands3dJsonl(summary.out,
                    Hands3dLines(t.views, t.matches, t.reference, t.batch, t.written()));
  return summary;
}

}  // namespace hoikit
