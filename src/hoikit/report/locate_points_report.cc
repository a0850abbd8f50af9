#include "hoikit/report/locate_points_report.h"

#include <string>
#include <vector>

#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {

std::string Ids(const std::vector<int>& ids) {
  std::vector<std::string> text;
  for (int id : ids) text.push_back(std::to_string(id));
  return JoinShortened(text);
}

}  // namespace

void PrintLocatePoints(const LocatePointsSummary& summary, FILE* out) {
  std::fprintf(out, "Camera poses from %d surveyed points (reprojection error, px)\n",
               summary.points);
  std::fprintf(out, "%-10s %8s %8s %s\n", "camera", "inliers", "rms", "outliers");
  for (const LocatedCamera& c : summary.cameras) {
    if (!c.pose.ok) {
      std::fprintf(out, "%-10s FAILED: %s\n", c.name.c_str(), c.pose.failure.c_str());
      continue;
    }
    std::fprintf(out, "%-10s %8d %8.3f %s\n", c.name.c_str(), c.pose.inliers,
                 c.pose.rms_px,
                 c.pose.outlier_ids.empty() ? "-" : Ids(c.pose.outlier_ids).c_str());
  }
  for (const LocatedCamera& c : summary.cameras) {
    if (!c.pose.ok) continue;
    std::fprintf(out, "%s residuals (id: px):", c.name.c_str());
    for (const PointResidual& r : c.pose.points) {
      std::fprintf(out, " %d: %.2f%s", r.id, r.error_px, r.inlier ? "" : " (outlier)");
    }
    std::fprintf(out, "\n");
    if (!c.pose.unknown_ids.empty()) {
      std::fprintf(out, "  %s: annotated ids without a surveyed position: %s\n",
                   c.name.c_str(), Ids(c.pose.unknown_ids).c_str());
    }
  }
  if (!summary.output.empty()) std::fprintf(out, "wrote %s\n", summary.output.c_str());
}

nlohmann::json LocatePointsJson(const LocatePointsSummary& summary) {
  nlohmann::json json;
  json["points"] = summary.points;
  json["cameras"] = nlohmann::json::object();
  json["failed"] = nlohmann::json::object();
  for (const LocatedCamera& c : summary.cameras) {
    if (!c.pose.ok) {
      json["failed"][c.name] = {{"error", c.pose.failure}};
      continue;
    }
    nlohmann::json residuals = nlohmann::json::array();
    for (const PointResidual& r : c.pose.points) {
      residuals.push_back({{"id", r.id},
                           {"du_px", JsonNumberOrNull(r.residual_px.x())},
                           {"dv_px", JsonNumberOrNull(r.residual_px.y())},
                           {"error_px", JsonNumberOrNull(r.error_px)},
                           {"inlier", r.inlier}});
    }
    json["cameras"][c.name] = {
        {"cam_from_world", RowMajorJson(c.pose.cam_from_world.ToMatrix4())},
        {"rms_px", JsonNumberOrNull(c.pose.rms_px)},
        {"inliers", c.pose.inliers},
        {"outlier_ids", c.pose.outlier_ids},
        {"unknown_ids", c.pose.unknown_ids},
        {"residuals", residuals}};
  }
  json["output"] = summary.output.string();
  json["timing_s"] = {{"locate_points", summary.seconds}};
  return json;
}

void PrintLocatePointsReport(const LocatePointsSummary& summary, bool json, FILE* out,
                             FILE* err) {
  if (json) {
    std::fprintf(out, "%s\n", LocatePointsJson(summary).dump(2).c_str());
  } else {
    PrintLocatePoints(summary, out);
  }
  for (const std::string& warning : summary.warnings) {
    std::fprintf(err, "hoikit locate-points: warning: %s\n", warning.c_str());
  }
  for (const LocatedCamera& c : summary.cameras) {
    if (!c.pose.ok) {
      std::fprintf(err, "hoikit locate-points: camera %s: %s\n", c.name.c_str(),
                   c.pose.failure.c_str());
    }
  }
}

}  // namespace hoikit
