#include "hoikit/report/hand_fit_report.h"

#include "hoikit/report/hands_report.h"
#include "hoikit/report/report_values.h"

namespace hoikit {

using nlohmann::json;

json HandsFitJson(const HandsFitSummary& summary) {
  json sides = json::array();
  for (const HandsFitSideSummary& s : summary.sides) {
    json shape = json::array();
    for (Eigen::Index i = 0; i < s.shape.size(); ++i) shape.push_back(s.shape(i));
    sides.push_back({{"side", s.side == HandSide::kLeft ? "left" : "right"},
                     {"model", s.model},
                     {"fitted", s.fit.fitted},
                     {"skipped", s.fit.skipped},
                     {"iterations", s.fit.iterations},
                     {"shape", shape},
                     {"reprojection_px", s.mean_reprojection_px},
                     {"keypoint3d_mm", s.mean_keypoint3d_mm}});
  }
  json out = {{"hand_frames", summary.hand_frames},
              {"skipped_frames", summary.skipped_frames},
              {"fit_seconds", summary.fit_seconds},
              {"frames_per_s", summary.FramesPerSecond()},
              {"sides", sides},
              {"penetration_mm3", summary.object ? json(summary.object->penetration_mm3)
                                                 : json()},
              {"max_penetration_mm3",
               summary.object ? json(summary.object->max_penetration_mm3) : json()},
              {"object_hand_frames", summary.object ? summary.object->hand_frames : 0},
              {"contact_fraction", nullptr},
              {"contact_vertices", 0},
              {"contact_fingertips", 0},
              {"contact_fingertip_max_mm", nullptr},
              {"contact_fingertip_median_mm", nullptr},
              {"contact_fingertip_fraction", nullptr},
              {"contact_fingertip_excess_max_mm", nullptr},
              {"triangulation", HandsTriangulateJson(summary.triangulate)},
              {"out", summary.out.string()},
              {"meshes_written", summary.meshes_written}};
  if (summary.evaluation) {
    const HandFitEvaluation& e = *summary.evaluation;
    out["evaluated_frames"] = e.frames;
    out["mpjpe_mm"] = e.mpjpe_mm;
    out["pa_mpjpe_mm"] = e.pa_mpjpe_mm;
    out["triangulated_mpjpe_mm"] = e.triangulated_mpjpe_mm;
    out["oracle_mpjpe_mm"] = e.oracle_mpjpe_mm;
    out["mpjpe_over_oracle"] =
        e.oracle_mpjpe_mm > 0.0 ? json(e.mpjpe_mm / e.oracle_mpjpe_mm) : json();
    out["mpvpe_mm"] = e.has_mesh ? json(e.mpvpe_mm) : json();
    out["pa_mpvpe_mm"] = e.has_mesh ? json(e.pa_mpvpe_mm) : json();
    out["contact_vertices"] = e.contact_vertices;
    if (e.contact_vertices > 0) out["contact_fraction"] = e.contact_fraction;
    out["contact_fingertips"] = e.contact_fingertips;
    if (e.contact_fingertips > 0) {
      out["contact_fingertip_max_mm"] = e.contact_fingertip_max_mm;
      out["contact_fingertip_median_mm"] = e.contact_fingertip_median_mm;
      out["contact_fingertip_fraction"] = e.contact_fingertip_fraction;
      out["contact_fingertip_excess_max_mm"] = e.contact_fingertip_excess_max_mm;
    }
  }
  return out;
}

void PrintHandsFit(const HandsFitSummary& summary, FILE* out) {
  std::fprintf(out, "%d hand-frames fitted, %d skipped (too few triangulated keypoints), "
               "%.1f frames/s\n",
               summary.hand_frames, summary.skipped_frames, summary.FramesPerSecond());
  for (const HandsFitSideSummary& s : summary.sides) {
    std::fprintf(out,
                 "%s hand (%s): %d frames, reprojection %.2f px, %.2f mm from the "
                 "triangulated keypoints, shape beta0 %.2f\n",
                 s.side == HandSide::kLeft ? "left" : "right", s.model.c_str(),
                 s.fit.fitted, s.mean_reprojection_px, s.mean_keypoint3d_mm,
                 s.shape.size() > 0 ? s.shape(0) : 0.0);
  }
  if (summary.evaluation) {
    const HandFitEvaluation& e = *summary.evaluation;
    std::fprintf(out,
                 "MPJPE %.3f mm (PA %.3f mm); triangulated %.3f mm on the same frames, "
                 "per-frame oracle %.3f mm\n",
                 e.mpjpe_mm, e.pa_mpjpe_mm, e.triangulated_mpjpe_mm, e.oracle_mpjpe_mm);
    if (e.has_mesh) {
      std::fprintf(out, "MPVPE %.3f mm, PA-MPVPE %.3f mm\n", e.mpvpe_mm, e.pa_mpvpe_mm);
    }
  }
  std::fprintf(out, "-> %s\n", summary.out.string().c_str());
}

}  // namespace hoikit
