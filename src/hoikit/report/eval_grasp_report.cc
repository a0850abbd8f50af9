#include "hoikit/report/eval_grasp_report.h"

namespace hoikit {

void PrintEvalGrasp(const EvalGraspSummary& summary, FILE* out) {
  const GraspSynthesisSummary& s = summary.summary;
  std::fprintf(out, "Grasp synthesis (seed 003 F): %d samples, %.3g mm voxels, contact < %.3g mm\n",
               s.samples, summary.pitch * 1e3, summary.contact_distance * 1e3);
  std::fprintf(out, "%-24s %7s %12s %10s %14s %9s\n", "sample", "contact", "Pen.V_mm3",
               "depth_mm", "contact_mm2", "collision");
  for (const EvalGraspSample& g : summary.samples) {
    std::fprintf(out, "%-24s %7s %12.1f %10.3f %14.1f %9s\n", g.name.c_str(),
                 g.metrics.contact ? "yes" : "no", g.metrics.penetration_volume * 1e9,
                 g.metrics.penetration_depth * 1e3, g.metrics.contact_area * 1e6,
                 g.metrics.collision ? "yes" : "no");
  }
  std::fprintf(out, "Con.R %.4f  Pen.V %.1f mm^3  Col.R %.4f  depth %.3f mm  contact %.1f mm^2\n",
               s.contact_ratio, s.mean_penetration_volume * 1e9, s.collision_ratio,
               s.mean_penetration_depth * 1e3, s.mean_contact_area * 1e6);
}

nlohmann::json EvalGraspJson(const EvalGraspSummary& summary) {
  const GraspSynthesisSummary& s = summary.summary;
  nlohmann::json json = {{"samples", s.samples},
                         {"pitch_m", summary.pitch},
                         {"contact_distance_m", summary.contact_distance},
                         {"Con_R", s.contact_ratio},
                         {"Pen_V_m3", s.mean_penetration_volume},
                         {"Col_R", s.collision_ratio},
                         {"depth_m", s.mean_penetration_depth},
                         {"contact_area_m2", s.mean_contact_area}};
  json["per_sample"] = nlohmann::json::array();
  for (const EvalGraspSample& g : summary.samples) {
    json["per_sample"].push_back({{"name", g.name},
                                  {"contact", g.metrics.contact},
                                  {"Pen_V_m3", g.metrics.penetration_volume},
                                  {"depth_m", g.metrics.penetration_depth},
                                  {"contact_area_m2", g.metrics.contact_area},
                                  {"collision", g.metrics.collision}});
  }
  return json;
}

}  // namespace hoikit
