#include "track_print.h"

#include <numbers>
#include <string>

namespace hoikit::cli {
namespace {

std::string StepList(const std::vector<int>& steps) {
  std::string s;
  for (int step : steps) s += (s.empty() ? "" : " ") + std::to_string(step);
  return s.empty() ? "-" : s;
}

void PrintTable(const BodyErrorTable& t, FILE* out) {
  std::fprintf(out, "%s - reprojection error (px)\n", t.body.c_str());
  std::fprintf(out, "  %-10s %8s %8s %8s %10s\n", "camera", "mean", "std", "median",
               "markers");
  for (const ErrorTableRow& row : t.rows) {
    std::fprintf(out, "  %-10s %8.4f %8.4f %8.4f %10d\n", row.camera.c_str(),
                 row.stats.mean_px, row.stats.std_px, row.stats.median_px,
                 row.num_markers);
  }
  const ErrorDirection& d = t.direction;
  std::fprintf(out,
               "  error direction: bias (%+.4f, %+.4f) px, cov [%.4f %.4f; %.4f %.4f] "
               "px^2, 1-sigma ellipse %.4f x %.4f px at %.1f deg\n",
               d.mean_px.x(), d.mean_px.y(), d.covariance_px2(0, 0),
               d.covariance_px2(0, 1), d.covariance_px2(1, 0), d.covariance_px2(1, 1),
               d.sigma_major_px, d.sigma_minor_px,
               d.major_angle_rad * 180.0 / std::numbers::pi);
}

}  // namespace

// The largest per-step 1-sigma of one body's poses (track_summary.json has them all).
void PrintLargestSigma(const char* body, const std::vector<const BodyPoseResult*>& poses,
                       const std::vector<int>& steps, FILE* out) {
  int at = -1;
  double rot = 0.0, trans = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i]->has_covariance() || poses[i]->rot_sigma_deg() <= rot) continue;
    rot = poses[i]->rot_sigma_deg();
    trans = poses[i]->trans_sigma_mm();
    at = steps[i];
  }
  if (at >= 0) {
    std::fprintf(out, "  %s: largest 1-sigma %.3f deg / %.3f mm (step %d)\n", body, rot,
                 trans, at);
  }
}

void PrintTrack(const TrackStageSummary& summary, FILE* out) {
  const TrackResult& r = summary.result;
  std::fprintf(out, "Tracking with %s\n", summary.rig.c_str());
  std::vector<int> single, none;
  for (const StepTrack& s : r.steps) {
    if (!s.object.ok) none.push_back(s.step);
    if (s.object.single_view()) single.push_back(s.step);
  }
  std::fprintf(out, "object: %d/%d steps tracked (single-view: %s; no pose: %s)\n",
               r.ObjectStepsTracked(), summary.steps_total, StepList(single).c_str(),
               StepList(none).c_str());
  for (std::size_t f = 0; f < summary.fingers.size(); ++f) {
    std::vector<int> fs, fn;
    for (const StepTrack& s : r.steps) {
      if (!s.fingers[f].ok) fn.push_back(s.step);
      if (s.fingers[f].single_view()) fs.push_back(s.step);
    }
    std::fprintf(out, "%s: %d/%d steps tracked (single-view: %s; no pose: %s)\n",
                 summary.fingers[f].c_str(), r.FingerStepsTracked(f), summary.steps_total,
                 StepList(fs).c_str(), StepList(fn).c_str());
  }
  std::fprintf(out, "Pose uncertainty (from each step's covariance):\n");
  std::vector<int> steps;
  std::vector<const BodyPoseResult*> object;
  for (const StepTrack& s : r.steps) {
    steps.push_back(s.step);
    object.push_back(&s.object);
  }
  PrintLargestSigma("object", object, steps, out);
  for (std::size_t f = 0; f < summary.fingers.size(); ++f) {
    std::vector<const BodyPoseResult*> finger;
    for (const StepTrack& s : r.steps) finger.push_back(&s.fingers[f]);
    PrintLargestSigma(summary.fingers[f].c_str(), finger, steps, out);
  }
  std::fprintf(out, "\n");
  for (const BodyErrorTable& t : summary.tables) {
    PrintTable(t, out);
    std::fprintf(out, "\n");
  }
  std::fprintf(out,
               "Rigid grasp: per-step object_from_finger against one for all steps\n");
  std::fprintf(out, "  %-8s %6s %10s %10s %10s %10s\n", "finger", "rigid", "rot max",
               "rot rms", "trans max", "trans rms");
  for (const RigidGraspResult& g : r.grasp) {
    if (!g.joint.ok) {
      std::fprintf(out, "  %-8s %6s %s\n", g.finger.c_str(), g.rigid ? "yes" : "no",
                   g.joint.failure.c_str());
      continue;
    }
    std::fprintf(out, "  %-8s %6s %8.4f deg %6.4f deg %7.4f mm %7.4f mm\n",
                 g.finger.c_str(), g.rigid ? "yes" : "no", g.rot_dev_deg_max,
                 g.rot_dev_deg_rms, g.trans_dev_mm_max, g.trans_dev_mm_rms);
  }
  for (const std::string& name : summary.not_in_rig) {
    std::fprintf(out, "camera %s is not in the rig: not used\n", name.c_str());
  }
  for (const std::string& path : summary.missing_images) {
    std::fprintf(out, "missing or unreadable image, tracked from the other cameras: %s\n",
                 path.c_str());
  }
  for (const auto& p : summary.outputs) std::fprintf(out, "wrote %s\n", p.c_str());
  std::fprintf(out, "track: %.2f s (detection %.2f s, solve %.2f s, write %.2f s)\n",
               summary.seconds, summary.detect_s, summary.solve_s, summary.write_s);
}

TrackStageSummary RunTrackAfterLocate(const std::string& session,
                                      const LocateSummary& locate) {
  if (locate.output.empty()) return {};
  return TrackSession(session, {});
}

void AddTrackComparisonJson(const std::string& session, nlohmann::json* json) {
  const nlohmann::json track = TrackComparisonJson(CompareTracking(session));
  for (auto it = track.begin(); it != track.end(); ++it) (*json)[it.key()] = it.value();
}

void PrintTrackComparison(const std::string& session, FILE* out) {
  const TrackComparison c = CompareTracking(session);
  if (!c.has_results) return;
  std::fprintf(out, "\nTracking against the ground truth (max over steps)\n");
  std::fprintf(out, "  %-8s %6s %10s %10s %9s %10s %10s %10s\n", "body", "steps",
               "rot deg", "trans mm", "reproj px", "rot 2+cam", "trans 2+cam",
               "contact mm");
  auto reproj = [](const BodyTrackComparison& b) {
    return b.reproj_mean_px ? *b.reproj_mean_px : -1.0;
  };
  std::fprintf(out, "  %-8s %2d/%-3d %10.4f %10.4f %9.4f\n", "object",
               c.object.steps_tracked, c.object.steps_total, c.object.rot_err_deg_max,
               c.object.trans_err_mm_max, reproj(c.object));
  for (const auto& [finger, b] : c.fingertips) {
    std::fprintf(out, "  %-8s %2d/%-3d %10.4f %10.4f %9.4f %10.4f %10.4f %10.4f\n",
                 finger.c_str(), b.steps_tracked, b.steps_total, b.rot_err_deg_max,
                 b.trans_err_mm_max, reproj(b), b.rot_err_deg_max_multiview,
                 b.trans_err_mm_max_multiview, b.contact_err_mm_max.value_or(-1.0));
  }
}

}  // namespace hoikit::cli
