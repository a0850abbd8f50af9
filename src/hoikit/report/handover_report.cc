#include "hoikit/report/handover_report.h"

#include "hoikit/report/report_values.h"

namespace hoikit {

using nlohmann::json;

namespace {

json AccuracyJson(const HandoverAccuracy& a) {
  json states = json::object();
  for (int s = 0; s < kNumHandoverStates; ++s) {
    states[std::string(HandoverStateName(static_cast<HandoverState>(s)))] = {
        {"frames", a.state_frames[s]}, {"correct", a.state_correct[s]}};
  }
  const HandoverPoseAccuracy& p = a.pose;
  return {{"frames_with_truth", a.frames},
          {"state_accuracy", a.state_accuracy},
          {"states", states},
          {"transition_latency_frames",
           {{"mean", a.latency.mean_frames},
            {"max", a.latency.max_frames},
            {"transitions", a.latency.transitions},
            {"matched", a.latency.matched},
            {"missed", a.latency.missed},
            {"spurious", a.latency.spurious}}},
          {"gate_recall", a.gate_recall},
          {"gate_precision", a.gate_precision},
          {"gate_frames", {{"truth", a.gate_truth_frames},
                           {"estimated", a.gate_frames},
                           {"true_positives", a.gate_true_positives}}},
          {"object_pose",
           {{"poses", p.poses},
            {"mean_adds_over_diameter", p.mean_adds_fraction},
            {"median_adds_over_diameter", p.median_adds_fraction},
            {"adds_below_10pct_diameter", p.adds_below_10pct},
            {"mean_rotation_error_deg", p.mean_rotation_error_deg},
            {"mean_translation_error_mm", p.mean_translation_error_mm},
            {"rotation_1sigma_covers", p.rotation_covered},
            {"translation_1sigma_covers", p.translation_covered},
            {"ambiguous", p.ambiguous}}}};
}

}  // namespace

json HandoverJson(const HandoverStageSummary& s) {
  json j = {{"sequences", s.sequences.size()},
            {"frames", s.frames},
            {"skipped_lines", s.skipped_lines},
            {"depth", {{"ok", s.depth_ok}, {"missing", s.depth_missing}, {"bad", s.depth_bad}}},
            {"gate_hand_object_frames", s.gated_frames},
            {"keypoint_model_skipped_frames", s.frames - s.gated_frames},
            {"keypoint_poses", s.keypoint_solves},
            {"keypoint_pose_us", s.keypoint_us},
            {"unknown_classes", s.unknown_classes},
            {"warnings", s.warnings_total},
            {"frames_per_s", s.frames_per_s},
            {"seconds", s.seconds},
            {"out", s.out_dir.string()}};
  if (s.accuracy) j.update(AccuracyJson(*s.accuracy));
  return j;
}

void PrintHandover(const HandoverStageSummary& s, FILE* file) {
  std::fprintf(file, "%s\n", s.BriefReport().c_str());
  if (s.accuracy) {
    const HandoverAccuracy& a = *s.accuracy;
    std::fprintf(file, "%-10s %8s %8s\n", "state", "frames", "correct");
    for (int i = 0; i < kNumHandoverStates; ++i) {
      std::fprintf(file, "%-10s %8d %7.1f%%\n",
                   std::string(HandoverStateName(static_cast<HandoverState>(i))).c_str(),
                   a.state_frames[i],
                   a.state_frames[i] > 0 ? 100.0 * a.state_correct[i] / a.state_frames[i] : 0.0);
    }
    const HandoverPoseAccuracy& p = a.pose;
    std::fprintf(file,
                 "object pose (%d frames): ADD-S mean %.1f %% of the diameter (median %.1f "
                 "%%, %.0f %% below 10 %%), rotation %.1f deg, translation %.1f mm; 1 sigma "
                 "covers rotation %.0f %%, translation %.0f %%; %d ambiguous\n",
                 p.poses, 100.0 * p.mean_adds_fraction, 100.0 * p.median_adds_fraction,
                 100.0 * p.adds_below_10pct, p.mean_rotation_error_deg,
                 p.mean_translation_error_mm, 100.0 * p.rotation_covered,
                 100.0 * p.translation_covered, p.ambiguous);
  }
  if (!s.unknown_classes.empty()) {
    std::fprintf(file, "unknown object classes (no pose): %s\n",
                 JoinShortened(s.unknown_classes).c_str());
  }
  std::fprintf(file, "results in %s\n", s.out_dir.string().c_str());
}

json SimulateHandoverJson(const std::filesystem::path& out,
                          const HandoverSimSessionSummary& s) {
  return {{"out", out.string()},          {"sequences", s.sequences},
          {"targets", s.targets},         {"frames", s.frames},
          {"depth_frames", s.depth_frames}, {"dropped_depth_frames", s.dropped_depth},
          {"depth_bytes", s.depth_bytes}, {"seconds", s.seconds}};
}

void PrintSimulateHandover(const std::filesystem::path& out,
                           const HandoverSimSessionSummary& s, FILE* file) {
  std::fprintf(file,
               "wrote %s: %zu sequences (targets %s), %d frames, %d depth frames (%.1f MB, "
               "%d dropped), %.1f s\n",
               out.string().c_str(), s.sequences.size(), JoinShortened(s.targets).c_str(),
               s.frames, s.depth_frames, s.depth_bytes / 1e6, s.dropped_depth, s.seconds);
  std::fprintf(file, "run: hoikit handover %s --json\n", out.string().c_str());
}

}  // namespace hoikit
