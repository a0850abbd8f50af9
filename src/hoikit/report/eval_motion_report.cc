#include "hoikit/report/eval_motion_report.h"

#include <numbers>

#include "hoikit/core/angles.h"

namespace hoikit {

void PrintEvalMotion(const EvalMotionSummary& summary, FILE* out) {
  std::fprintf(out, "Motion forecasting (Eq. 12): %zu horizons, %d joints\n",
               summary.horizons.size(), summary.joints);
  std::fprintf(out, "%-24s %7s %10s %10s %10s\n", "horizon", "frames", "J_e_mm", "T_e_mm",
               "R_e_deg");
  for (const HorizonErrors& h : summary.horizons) {
    std::fprintf(out, "%-24s %7d %10.3f %10.3f %10.3f\n", h.horizon.c_str(), h.frames,
                 h.joint_error * 1e3, h.translation_error * 1e3, h.rotation_error * kDegreesPerRadian);
  }
  std::fprintf(out, "%-24s %7s %10.3f %10.3f %10.3f\n", "mean", "", summary.joint_error * 1e3,
               summary.translation_error * 1e3, summary.rotation_error * kDegreesPerRadian);
}

nlohmann::json EvalMotionJson(const EvalMotionSummary& summary) {
  nlohmann::json json;
  json["joints"] = summary.joints;
  json["mean"] = {{"J_e_m", summary.joint_error},
                  {"T_e_m", summary.translation_error},
                  {"R_e_rad", summary.rotation_error}};
  json["horizons"] = nlohmann::json::array();
  for (const HorizonErrors& h : summary.horizons) {
    json["horizons"].push_back({{"horizon", h.horizon},
                                {"frames", h.frames},
                                {"J_e_m", h.joint_error},
                                {"T_e_m", h.translation_error},
                                {"R_e_rad", h.rotation_error}});
  }
  return json;
}

}  // namespace hoikit
