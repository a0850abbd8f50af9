#include "hoikit/report/locate_report.h"

#include "hoikit/report/report_values.h"

namespace hoikit {

void PrintLocate(const LocateSummary& summary, FILE* out) {
  std::fprintf(out,
               "Camera pose estimation - reprojection error (px), as the mass-distribution "
               "thesis' Table 6.2\n");
  std::fprintf(out, "%-10s %7s %7s %7s %7s %8s %8s %8s %8s\n", "camera", "mean", "median",
               "std", "rms", "markers", "distinct", "unknown", "outlier");
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.ok) {
      std::fprintf(out, "%-10s FAILED: %s\n", c.name.c_str(), c.failure.c_str());
      continue;
    }
    const CameraExtrinsics& e = c.extrinsics;
    std::fprintf(out, "%-10s %7.4f %7.4f %7.4f %7.4f %8d %8d %8d %8d\n", c.name.c_str(),
                 e.stats.mean_px, e.stats.median_px, e.stats.std_px, e.stats.rms_px,
                 e.num_markers, e.num_distinct_markers, e.unknown_id_detections,
                 e.outlier_detections);
  }
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.unreadable.empty()) {
      std::fprintf(out, "  %s: skipped capture images: %s\n", c.name.c_str(),
                   JoinShortened(c.unreadable).c_str());
    }
    if (!c.extrinsics.unknown_ids.empty()) {
      std::vector<std::string> ids;
      for (int id : c.extrinsics.unknown_ids) ids.push_back(std::to_string(id));
      std::fprintf(out, "  %s: ignored %d detections of ids not in the box map: %s\n",
                   c.name.c_str(), c.extrinsics.unknown_id_detections,
                   JoinShortened(ids).c_str());
    }
  }
  if (!summary.output.empty()) std::fprintf(out, "wrote %s\n", summary.output.c_str());
  std::fprintf(out, "locate: %.2f s (detection %.2f s, solve %.2f s)\n", summary.seconds,
               summary.detect_s, summary.solve_s);
}

nlohmann::json LocateJson(const LocateSummary& summary) {
  nlohmann::json json;
  json["cameras"] = nlohmann::json::object();
  json["failed"] = nlohmann::json::object();
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.ok) {
      json["failed"][c.name] = {{"error", c.failure}};
      continue;
    }
    const CameraExtrinsics& e = c.extrinsics;
    json["cameras"][c.name] = {{"cam_from_box", RowMajorJson(e.cam_from_box.ToMatrix4())},
                               {"mean_px", JsonNumberOrNull(e.stats.mean_px)},
                               {"median_px", JsonNumberOrNull(e.stats.median_px)},
                               {"std_px", JsonNumberOrNull(e.stats.std_px)},
                               {"rms_px", JsonNumberOrNull(e.stats.rms_px)},
                               {"markers", e.num_markers},
                               {"distinct_markers", e.num_distinct_markers},
                               {"unknown_id_detections", e.unknown_id_detections},
                               {"unknown_ids", e.unknown_ids},
                               {"outlier_detections", e.outlier_detections},
                               {"other_body_detections", c.other_body_detections},
                               {"unreadable", c.unreadable}};
  }
  json["output"] = summary.output.string();
  json["timing_s"] = {{"locate", summary.seconds},
                      {"locate_detect", summary.detect_s},
                      {"locate_solve", summary.solve_s}};
  return json;
}

void PrintLocateReport(const LocateSummary& summary, bool json, FILE* out, FILE* err) {
  if (json) {
    std::fprintf(out, "%s\n", LocateJson(summary).dump(2).c_str());
  } else {
    PrintLocate(summary, out);
  }
  for (const std::string& warning : summary.warnings) {
    std::fprintf(err, "hoikit locate: warning: %s\n", warning.c_str());
  }
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.ok) {
      std::fprintf(err, "hoikit locate: camera %s: %s\n", c.name.c_str(),
                   c.failure.c_str());
    }
  }
}

}  // namespace hoikit
