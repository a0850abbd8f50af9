#include "hoikit/report/hands_report.h"

#include "hoikit/core/logging.h"
#include "hoikit/report/sync_report.h"

namespace hoikit {

using nlohmann::json;

json HandsImportJson(const HandsImportSummary& s) {
  return {{"format", s.format_name},
          {"camera", s.camera},
          {"frames", s.frames},
          {"hands", s.hands},
          {"skipped", s.skipped.size()},
          {"keypoints_outside_image", s.keypoints_outside_image},
          {"has_time", s.has_time},
          {"out", s.out.string()}};
}

void PrintHandsImport(const HandsImportSummary& s, FILE* out) {
  std::fprintf(out,
               "%d frames, %d hands, %zu records skipped, %d keypoints outside the "
               "image kept as not detected -> %s%s\n",
               s.frames, s.hands, s.skipped.size(), s.keypoints_outside_image,
               s.out.c_str(),
               s.has_time ? "" : " (no times: give --timestamps or --fps)");
}

void LogSkippedImportRecord(const LineIssue& issue, const std::string& input) {
  if (issue.line > 0) {
    spdlog::warn("{}:{}: skipped: {}", input, issue.line, issue.message);
  } else {
    spdlog::warn("skipped: {}", issue.message);
  }
}

nlohmann::ordered_json HandsDetectJson(const HandsDetectSummary& s) {
  return {{"frames", s.frames},
          {"frames_with_hands", s.frames_with_hands},
          {"hands", s.hands},
          {"unreadable", s.unreadable},
          {"palm_detector_runs", s.palm_detector_runs},
          {"landmark_runs", s.landmark_runs},
          {"model", std::string(ModelComplexityName(s.model))},
          {"tracking", s.tracking},
          {"ms_per_frame", s.MsPerFrame()},
          {"out", s.out}};
}

void PrintHandsDetect(const HandsDetectSummary& s, FILE* out) {
  std::fprintf(
      out,
      "hands detect: %ld frames, %ld with hands, %ld hands; %ld unreadable; palm "
      "detector on %ld frames; %.1f ms per frame (%s model%s)\n",
      s.frames, s.frames_with_hands, s.hands, static_cast<long>(s.unreadable.size()),
      s.palm_detector_runs, s.MsPerFrame(),
      std::string(ModelComplexityName(s.model)).c_str(), s.tracking ? ", tracking" : "");
}

void LogUnreadableImage(const std::string& path) {
  spdlog::warn("skipping unreadable image {}", path);
}

json HandsTriangulateJson(const HandsTriangulateSummary& summary) {
  const BatchTriangulationSummary& s = summary.triangulation;
  const double rate = summary.KeypointsPerSecond();
  json j = {{"method", std::string(ToString(summary.method))},
            {"sync", summary.sync_source},
            {"rows", summary.rows},
            {"points", s.num_points},
            {"triangulated", s.num_ok},
            {"missing", s.num_points - s.num_ok},
            {"too_few_views", s.num_too_few_views},
            {"no_consensus", s.num_no_consensus},
            {"observations", s.num_observations},
            {"valid_observations", s.num_valid_observations},
            {"valid_fraction", summary.ValidFraction()},
            {"inlier_radius_px", summary.inlier_radius_px},
            {"skipped_lines", static_cast<long>(summary.skipped_lines.size())},
            {"seconds", s.seconds},
            {"threads", summary.threads},
            {"keypoints_per_s", rate},
            {"keypoints_per_s_per_thread", rate / summary.threads},
            {"out", summary.out.string()}};
  json noise = json::object(), radius = json::object();
  for (std::size_t v = 0; v < summary.cameras.size(); ++v) {
    noise[summary.cameras[v]] = s.noise_sigma_px[v];
    radius[summary.cameras[v]] = s.radius_px[v];
  }
  j["noise_sigma_px"] = noise;
  j["radius_px"] = radius;
  if (summary.sync) j["sync_summary"] = SyncJson(*summary.sync);
  if (summary.smooth) j["smooth"] = HandsSmoothJson(summary);
  if (summary.evaluation) {
    const TriangulationEvaluation& e = *summary.evaluation;
    j["mpjpe_mm"] = e.mpjpe_mm;
    j["oracle_mpjpe_mm"] = e.oracle_mpjpe_mm;
    j["mpjpe_over_oracle"] = e.oracle_mpjpe_mm > 0 ? e.mpjpe_mm / e.oracle_mpjpe_mm : 0.0;
    j["outlier_rejection"] = e.outlier_rejection;
    j["false_rejection"] = e.false_rejection;
    j["evaluated_points"] = e.num_points;
    j["missing_with_truth"] = e.num_missing;
    j["gross_observations"] = e.num_gross;
    j["good_observations"] = e.num_good;
  }
  return j;
}

json HandsSmoothJson(const HandsTriangulateSummary& summary) {
  if (!summary.smooth || !summary.smoothing) return nullptr;
  const SmoothTriangulationOptions& o = *summary.smoothing;
  const SmoothTriangulationSummary& s = *summary.smooth;
  json j = {{"formulation", !summary.anipose_formulation ? "hoikit"
                            : o.all_views                ? "anipose"
                                                         : "anipose-ransac"},
            {"loss", std::string(ToString(o.loss))},
            {"loss_scale", o.loss_scale},
            {"sigma_px", o.sigma_px},
            {"all_views", o.all_views},
            {"temporal_order", o.temporal_order},
            {"acceleration_sigma_m_s2", o.acceleration_sigma},
            {"velocity_sigma_m_s", o.velocity_sigma},
            {"bone_lengths", o.bone_lengths},
            {"palm_edges", o.palm_edges},
            {"bone_sigma_m", o.bone_sigma_m},
            {"max_gap_frames", o.max_gap_frames},
            {"max_gap_s", o.tracks.max_gap_s},
            {"reclassify_rounds", o.reclassify_rounds},
            {"hand_frames", s.hand_frames},
            {"segments", s.segments},
            {"measured_points", s.measured_points},
            {"filled_points", s.filled_points},
            {"missing_points", s.missing_points},
            {"skipped_frames", s.skipped_frames},
            {"valid_before", s.valid_before},
            {"valid_after", s.valid_after},
            {"iterations", s.iterations},
            {"initial_cost", s.initial_cost},
            {"final_cost", s.final_cost},
            {"row_times", s.row_times},
            {"seconds", s.seconds},
            {"frames_per_s", s.FramesPerSecond()}};
  json lengths = json::object();
  for (const auto& [side, edges] : summary.edge_length_m) {
    json mm = json::array();
    for (const double l : edges) mm.push_back(1e3 * l);
    lengths[std::string(HandSideName(side))] = mm;
  }
  j["edge_length_mm"] = lengths;
  if (summary.smooth_evaluation) {
    const SmoothEvaluation& e = *summary.smooth_evaluation;
    j["mpjpe_mm"] = e.refined.mpjpe_mm;
    j["oracle_mpjpe_mm"] = e.refined.oracle_mpjpe_mm;
    j["mpjpe_over_oracle"] = e.refined.oracle_mpjpe_mm > 0
                                 ? e.refined.mpjpe_mm / e.refined.oracle_mpjpe_mm
                                 : 0.0;
    if (summary.evaluation) j["per_frame_mpjpe_mm"] = summary.evaluation->mpjpe_mm;
    j["evaluated_points"] = e.refined.num_points;
    j["outlier_rejection"] = e.refined.outlier_rejection;
    j["false_rejection"] = e.refined.false_rejection;
    j["filled_points_with_truth"] = e.filled_points;
    j["filled_mpjpe_mm"] = e.filled_mpjpe_mm;
    j["edge_length_error_mm"] = e.edge_length_error_mm;
  }
  return j;
}

void PrintHandsTriangulate(const HandsTriangulateSummary& summary, FILE* out) {
  const BatchTriangulationSummary& s = summary.triangulation;
  std::fprintf(
      out, "%d of %d points triangulated (%s, sync by %s), %.1f %% of %ld views valid\n",
      s.num_ok, s.num_points, std::string(ToString(summary.method)).c_str(),
      summary.sync_source.c_str(), 100.0 * summary.ValidFraction(), s.num_observations);
  std::fprintf(out, "%.0f keypoints/s on %d threads\n", summary.KeypointsPerSecond(),
               summary.threads);
  if (summary.evaluation) {
    std::fprintf(out,
                 "MPJPE %.3f mm (oracle %.3f mm), outliers rejected %.1f %%, good views "
                 "rejected %.2f %%\n",
                 summary.evaluation->mpjpe_mm, summary.evaluation->oracle_mpjpe_mm,
                 100.0 * summary.evaluation->outlier_rejection,
                 100.0 * summary.evaluation->false_rejection);
  }
  if (summary.smooth) {
    const SmoothTriangulationSummary& m = *summary.smooth;
    std::fprintf(out,
                 "smoothed %d hand frames (%d segments) at %.0f frames/s: %d points "
                 "refined, %d filled, %d missing, %d frames skipped\n",
                 m.hand_frames, m.segments, m.FramesPerSecond(), m.measured_points,
                 m.filled_points, m.missing_points, m.skipped_frames);
  }
  if (summary.smooth_evaluation) {
    const SmoothEvaluation& e = *summary.smooth_evaluation;
    std::fprintf(out,
                 "smoothed MPJPE %.3f mm (oracle %.3f mm), filled points %.3f mm, bone "
                 "lengths off by %.3f mm\n",
                 e.refined.mpjpe_mm, e.refined.oracle_mpjpe_mm, e.filled_mpjpe_mm,
                 e.edge_length_error_mm);
  }
  std::fprintf(out, "wrote %s\n", summary.out.c_str());
}

void LogSkippedKeypointLine(const SkippedKeypointLine& s) {
  spdlog::warn("{}:{}: malformed line skipped: {}", s.file.string(), s.issue.line,
               s.issue.message);
}

}  // namespace hoikit
