#include "hoikit/report/track_report.h"

#include <numbers>
#include <string>

#include "hoikit/io/tracking/track_summary_json.h"
#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {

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

}  // namespace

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

nlohmann::json TrackJson(const TrackStageSummary& summary) {
  return TrackSummaryJson(summary);
}

void PrintTrackReport(const TrackStageSummary& summary, bool json, FILE* out, FILE* err) {
  if (json) {
    std::fprintf(out, "%s\n", TrackJson(summary).dump(2).c_str());
  } else {
    PrintTrack(summary, out);
  }
  for (const std::string& warning : summary.warnings) {
    std::fprintf(err, "hoikit track: warning: %s\n", warning.c_str());
  }
  if (summary.NumStepsWithoutObjectPose() > 0) {
    std::fprintf(err, "hoikit track: the object has no pose at %d of %d steps\n",
                 summary.NumStepsWithoutObjectPose(), summary.steps_total);
  }
}

}  // namespace hoikit
