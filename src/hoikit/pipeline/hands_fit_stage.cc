#include "hoikit/pipeline/hands_fit_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/median.h"
#include "hoikit/core/parallel.h"
#include "hoikit/io/base/ply_writer.h"
#include "hoikit/io/hands/hand_fit_jsonl.h"
#include "hoikit/io/hands/multiview_truth.h"
#include "hoikit/metrics/hand_eval.h"
#include "hoikit/pipeline/hand_fit_object.h"
#include "hoikit/pipeline/hand_fit_truth.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

int SideIndex(HandSide side) { return side == HandSide::kLeft ? 0 : 1; }

std::vector<FitCamera> FitCameras(const ViewSet& views) {
  std::vector<FitCamera> cameras;
  for (const View& v : views.views) {
    FitCamera c;
    c.rotation = v.rotation;
    c.translation = v.translation;
    c.fx = v.camera.fx();
    c.fy = v.camera.fy();
    cameras.push_back(c);
  }
  return cameras;
}

// Per side, one fit frame per row: the valid observations and the triangulated points.
std::array<std::vector<HandFitFrame>, 2> FitFrames(const TriangulatedHandSession& t) {
  std::array<std::vector<HandFitFrame>, 2> frames;
  for (auto& side : frames) {
    side.resize(t.matches.row_time.size());
    for (std::size_t r = 0; r < side.size(); ++r) side[r].t = t.matches.row_time[r];
  }
  const BatchTriangulation& result = t.written();
  for (std::size_t p = 0; p < t.batch.keys.size(); ++p) {
    const PointKey& key = t.batch.keys[p];
    HandFitFrame& frame = frames[SideIndex(key.side)][key.row];
    const RobustPoint& point = result.points[p];
    if (point.ok()) frame.keypoints3d[key.keypoint] = point.point_in_rig;
    const auto observations = t.batch.batch.Point(p);
    for (std::size_t i = 0; i < observations.size(); ++i) {
      FitObservation o;
      o.valid = point.ok() && (point.valid >> i & 1);
      o.camera = observations[i].view;
      o.keypoint = key.keypoint;
      o.normalised = observations[i].normalised;
      o.score = observations[i].score;
      frame.observations.push_back(o);
    }
  }
  return frames;
}

bool HasPoints(const std::vector<HandFitFrame>& frames) {
  for (const HandFitFrame& f : frames)
    for (const auto& p : f.keypoints3d)
      if (p) return true;
  return false;
}

double Mean(double sum, int n) { return n > 0 ? sum / n : 0.0; }

// The penetration volume of every fitted hand-frame with an object.
HandObjectSummary MeasureObject(
    const HandModels& models, const HandFitOptions& options,
    const std::array<std::optional<HandFit>, 2>& fits,
    const std::vector<std::optional<ObjectSurface>>& objects) {
  HandObjectSummary out;
  for (int s = 0; s < 2; ++s) {
    if (!fits[s]) continue;
    for (std::size_t r = 0; r < objects.size(); ++r) {
      if (!objects[r] || !fits[s]->frames[r]) continue;
      const PosedHandMesh mesh =
          PoseFittedHand(*models[s], options.space, fits[s]->shape, *fits[s]->frames[r]);
      // Hand-frames near the object only (a hand far from it is not holding it).
      if (FindContactPairs(mesh.vertices, *objects[r], options.contact_search_m, 0.0).empty())
        continue;
      const double mm3 = 1e9 * PenetrationVolume(mesh.vertices, models[s]->arrays().faces,
                                                 *objects[r], options.contact_search_m);
      out.penetration_mm3 += mm3;
      out.max_penetration_mm3 = std::max(out.max_penetration_mm3, mm3);
      ++out.hand_frames;
    }
  }
  out.penetration_mm3 = Mean(out.penetration_mm3, out.hand_frames);
  return out;
}

// The hand vertices within kContactM of the object's surface in the truth, and (summed
// into contact_fraction) those of them the fit keeps within kContactM; for the
// fingertips (`tips`) among them, the fitted tip's distance to the surface, metres, and
// the largest amount by which it exceeds the true tip's.
constexpr double kContactM = 0.002;
void CountContacts(const TriangleMesh& placed, const ObjectSurface& surface,
                   const Eigen::Matrix3Xd& truth, const Eigen::Matrix3Xd& fitted,
                   const std::array<int, kMeshTips>& tips, HandFitEvaluation* e,
                   std::vector<double>* tip_distances_m) {
  // Closest object vertices within 1 cm first: the exact distance only for those.
  for (const ContactPair& p : FindContactPairs(truth, surface, 0.01, 0.0)) {
    if (DistanceToSurface(placed, truth.col(p.hand_vertex)) > kContactM) continue;
    ++e->contact_vertices;
    const double distance = DistanceToSurface(placed, fitted.col(p.hand_vertex));
    e->contact_fraction += distance <= kContactM;
    if (std::find(tips.begin(), tips.end(), p.hand_vertex) != tips.end()) {
      tip_distances_m->push_back(distance);
      e->contact_fingertip_excess_max_mm =
          std::max(e->contact_fingertip_excess_max_mm,
                   1000.0 * (distance - DistanceToSurface(placed, truth.col(p.hand_vertex))));
    }
  }
}

void SummariseTipContacts(const std::vector<double>& distances_m, HandFitEvaluation* e) {
  e->contact_fingertips = static_cast<int>(distances_m.size());
  if (distances_m.empty()) return;
  e->contact_fingertip_max_mm =
      1000.0 * *std::max_element(distances_m.begin(), distances_m.end());
  e->contact_fingertip_median_mm = 1000.0 * Median(distances_m);
  e->contact_fingertip_fraction =
      static_cast<double>(std::count_if(distances_m.begin(), distances_m.end(),
                                        [](double d) { return d <= kContactM; })) /
      distances_m.size();
}

}  // namespace

void HandsFitOptions::Check() const {
  triangulate.Check();
  fit.Check();
  const bool object_mesh_with_poses = object_mesh.empty() == object_poses.empty();
  HOIKIT_CHECK_OPTION(HandsFitOptions, object_mesh_with_poses, object_mesh_with_poses);
}

double HandsFitSummary::FramesPerSecond() const {
  return fit_seconds > 0.0 ? hand_frames / fit_seconds : 0.0;
}

std::string HandsFitSummary::BriefReport() const {
  std::string out = fmt::format(
      "Hands fit: {} hand-frames fitted ({} skipped: too few triangulated keypoints) at "
      "{:.1f} frames/s",
      hand_frames, skipped_frames, FramesPerSecond());
  for (const HandsFitSideSummary& s : sides) {
    out += fmt::format(
        "; {} hand: reprojection {:.2f} px, {:.2f} mm from the "
        "triangulated keypoints",
        s.side == HandSide::kLeft ? "left" : "right", s.mean_reprojection_px,
        s.mean_keypoint3d_mm);
  }
  if (evaluation) {
    const HandFitEvaluation& e = *evaluation;
    out += fmt::format(
        ". Ground truth: MPJPE {:.3f} mm (triangulated {:.3f} mm on the same frames, "
        "per-frame oracle {:.3f} mm)",
        e.mpjpe_mm, e.triangulated_mpjpe_mm, e.oracle_mpjpe_mm);
    if (e.has_mesh) {
      out +=
          fmt::format(", MPVPE {:.3f} mm, PA-MPVPE {:.3f} mm", e.mpvpe_mm, e.pa_mpvpe_mm);
    }
  }
  if (object) {
    out += fmt::format(
        ". Object: {} hand-frames, penetration {:.1f} mm^3 a frame (max {:.1f})",
        object->hand_frames, object->penetration_mm3, object->max_penetration_mm3);
    if (evaluation && evaluation->contact_vertices > 0) {
      out +=
          fmt::format(", {:.0f} % of the {} vertices in contact within 2 mm",
                      100.0 * evaluation->contact_fraction, evaluation->contact_vertices);
      if (evaluation->contact_fingertips > 0) {
        out += fmt::format(
            "; the {} fingertips in contact {:.2f} mm from the surface (median; max "
            "{:.2f} mm)",
            evaluation->contact_fingertips, evaluation->contact_fingertip_median_mm,
            evaluation->contact_fingertip_max_mm);
      }
    }
  }
  return out + ".";
}

HandsFitSummary FitHandSession(const fs::path& session, const HandsFitOptions& options,
                               const HandsTriangulateCallbacks& callbacks) {
  options.Check();
  const HandModels models = LoadHandModels(options.models);
  const std::optional<FitObject> object =
      options.object_mesh.empty()
          ? std::nullopt
          : std::optional(ReadFitObject(options.object_mesh, options.object_poses));

  TriangulatedHandSession t =
      TriangulateHandSessionInMemory(session, options.triangulate, callbacks);
  HandsFitSummary summary;
  summary.triangulate = t.summary;
  const std::vector<FitCamera> cameras = FitCameras(t.views);
  const std::array<std::vector<HandFitFrame>, 2> frames = FitFrames(t);
  HandFitOptions fit_options = options.fit;
  fit_options.threads = NumThreads();
  std::vector<std::int64_t> reference_frames;
  for (const auto& frames_of_row : t.matches.row_frames)
    reference_frames.push_back(frames_of_row[t.reference]);
  const std::vector<std::optional<ObjectSurface>> objects =
      object ? ObjectSurfaces(*object, reference_frames)
             : std::vector<std::optional<ObjectSurface>>{};
  std::array<std::optional<HandFit>, 2> fits;
  for (int s = 0; s < 2; ++s) {
    if (!HasPoints(frames[s])) continue;
    try {
      fits[s] = FitHandSequence(*models[s], cameras, frames[s], fit_options, objects);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::kBadInput || options.models[s].empty()) throw;
      ThrowBadInput(e.what(), {options.models[s].string()});
    }
    const HandFit& fit = *fits[s];
    HandsFitSideSummary side;
    side.side = s == 0 ? HandSide::kLeft : HandSide::kRight;
    side.model = models[s]->arrays().description;
    side.fit = fit.summary;
    side.shape = fit.shape;
    double reprojection = 0.0, distance = 0.0;
    for (const auto& f : fit.frames) {
      if (!f) continue;
      reprojection += f->reprojection_px;
      distance += 1000.0 * f->keypoint3d_m;
    }
    side.mean_reprojection_px = Mean(reprojection, fit.summary.fitted);
    side.mean_keypoint3d_mm = Mean(distance, fit.summary.fitted);
    summary.hand_frames += fit.summary.fitted;
    // Rows where the hand was seen but not fitted.
    for (std::size_t r = 0; r < frames[s].size(); ++r) {
      bool seen = false;
      for (const auto& p : frames[s][r].keypoints3d) seen |= p.has_value();
      summary.skipped_frames += seen && !fit.frames[r];
    }
    summary.fit_seconds += fit.summary.seconds;
    summary.sides.push_back(std::move(side));
  }

  // Outputs.
  std::vector<FittedRow> rows;
  std::vector<std::size_t> match_row;  // per written row, its row of the matches
  summary.out = options.out.empty() ? session / "hands" / "hand_fit.jsonl" : options.out;
  const fs::path mesh_dir = summary.out.parent_path() / "meshes";
  if (options.meshes) CreateOutputFolder(mesh_dir);
  for (std::size_t r = 0; r < t.matches.row_time.size(); ++r) {
    FittedRow row;
    row.frame = t.matches.row_frames[r][t.reference];
    row.camera = t.matches.cameras[t.reference];
    row.t = t.matches.row_time[r];
    for (int s = 0; s < 2; ++s) {
      if (!fits[s] || !fits[s]->frames[r]) continue;
      FittedHandRecord record;
      record.side = s == 0 ? HandSide::kLeft : HandSide::kRight;
      record.space = options.fit.space;
      record.shape = fits[s]->shape;
      record.fit = *fits[s]->frames[r];
      if (options.meshes) {
        const PosedHandMesh mesh =
            PoseFittedHand(*models[s], options.fit.space, fits[s]->shape, record.fit);
        PlyMesh ply;
        for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
          ply.vertices.push_back(mesh.vertices.col(v));
        const Eigen::Matrix3Xi& faces = models[s]->arrays().faces;
        for (Eigen::Index f = 0; f < faces.cols(); ++f)
          ply.faces.push_back({faces(0, f), faces(1, f), faces(2, f)});
        ply.comment = "hoikit hands fit: " + models[s]->arrays().description;
        WritePlyAscii(
            mesh_dir / fmt::format("{}_{:06d}.ply", s == 0 ? "left" : "right", row.frame),
            ply);
        ++summary.meshes_written;
      }
      row.hands.push_back(std::move(record));
    }
    if (row.hands.empty()) continue;
    rows.push_back(std::move(row));
    match_row.push_back(r);
  }
  WriteHandFitJsonl(summary.out, rows);
  if (object) summary.object = MeasureObject(models, options.fit, fits, objects);

  // Against the truth.
  if (!HasMultiviewTruth(session)) return summary;
  const HandFitTruthPairs pairs =
      PairHandFitsWithTruth(rows, session, models, summary.out.string());
  if (pairs.gt.empty()) return summary;
  HandFitEvaluation e;
  double triangulated = 0.0;
  for (std::size_t i = 0; i < pairs.gt.size(); ++i) {
    const HandFitFrame& frame = frames[pairs.sides[i]][match_row[pairs.rows[i]]];
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      if (!frame.keypoints3d[k]) continue;
      triangulated += (*frame.keypoints3d[k] - pairs.gt[i].keypoints.col(k)).norm();
      ++e.triangulated_points;
    }
  }
  const HandEvalSummary eval = EvaluateHands(pairs.gt, pairs.pred);
  e.frames = static_cast<int>(pairs.gt.size());
  e.mpjpe_mm = 1000.0 * eval.keypoints.mean;
  e.pa_mpjpe_mm = 1000.0 * eval.keypoints_pa.mean;
  e.triangulated_mpjpe_mm = 1000.0 * Mean(triangulated, e.triangulated_points);
  if (summary.triangulate.evaluation) {
    e.oracle_mpjpe_mm = summary.triangulate.evaluation->oracle_mpjpe_mm;
  }
  if (object && pairs.has_mesh) {
    std::vector<double> tip_distances_m;
    for (std::size_t i = 0; i < pairs.gt.size(); ++i) {
      const std::size_t r = match_row[pairs.rows[i]];
      const std::optional<TriangleMesh> placed =
          PlacedObjectMesh(*object, reference_frames[r]);
      if (!placed) continue;
      CountContacts(*placed, *objects[r], pairs.gt[i].vertices, pairs.pred[i].vertices,
                    models[pairs.sides[i]]->arrays().tip_vertices, &e, &tip_distances_m);
    }
    if (e.contact_vertices > 0) e.contact_fraction /= e.contact_vertices;
    SummariseTipContacts(tip_distances_m, &e);
  }
  e.has_mesh = pairs.has_mesh && eval.vertices && eval.vertices_pa;
  if (e.has_mesh) {
    e.mpvpe_mm = 1000.0 * eval.vertices->mean;
    e.pa_mpvpe_mm = 1000.0 * eval.vertices_pa->mean;
  }
  summary.evaluation = e;
  return summary;
}

}  // namespace hoikit
