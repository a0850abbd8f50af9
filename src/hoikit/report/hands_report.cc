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
  std::fprintf(out, "wrote %s\n", summary.out.c_str());
}

void LogSkippedKeypointLine(const SkippedKeypointLine& s) {
  spdlog::warn("{}:{}: malformed line skipped: {}", s.file.string(), s.issue.line,
               s.issue.message);
}

}  // namespace hoikit
