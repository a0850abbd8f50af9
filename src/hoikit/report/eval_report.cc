#include "hoikit/report/eval_report.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace hoikit {
namespace {

using nlohmann::json;

// "12.345" with `digits` decimals, or "-" when not finite.
std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

// One row of a two- or three-column table.
void PrintRow(FILE* out, const std::string& name, const std::string& a,
              const std::string& b = "") {
  std::fprintf(out, "  %-26s %12s %12s\n", name.c_str(), a.c_str(), b.c_str());
}

// The point errors of a hand evaluation in print order: the JSON key's stem and the
// table's label. Vertex errors only when the files have vertices.
struct HandError {
  const char* key;
  const char* label;
  const PointErrorSummary* error;
};

std::vector<HandError> HandErrors(const HandEvalSummary& s) {
  std::vector<HandError> errors = {
      {"mpjpe", "MPJPE (mm)", &s.keypoints},
      {"rr_mpjpe", "MPJPE root-relative (mm)", &s.keypoints_root_relative},
      {"pa_mpjpe", "PA-MPJPE (mm)", &s.keypoints_pa},
      {"sc_tr_mpjpe", "MPJPE scale-transl. (mm)", &s.keypoints_scale_translation}};
  if (s.vertices) errors.push_back({"mpvpe", "MPVPE (mm)", &*s.vertices});
  if (s.vertices_pa) errors.push_back({"pa_mpvpe", "PA-MPVPE (mm)", &*s.vertices_pa});
  return errors;
}

}  // namespace

json EvalHandJson(const EvalHandSummary& summary) {
  const HandEvalSummary& s = summary.eval;
  json j;
  j["format"] = std::string(HandBenchmarkName(summary.format));
  j["frames"] = s.num_frames;
  j["evaluated_frames"] = s.num_evaluated;
  j["failed_frame_count"] = s.failed_frames.size();
  j["failed_frames"] = s.failed_frames;
  j["pa_alignment"] = PaConventionName(s.pa_convention);
  for (const HandError& e : HandErrors(s)) {
    j[std::string(e.key) + "_mm"] = e.error->mean * 1e3;
    j[std::string(e.key) + "_auc"] = e.error->auc;
  }
  j["auc_range_mm"] = {s.keypoints.thresholds.front() * 1e3,
                       s.keypoints.thresholds.back() * 1e3};
  if (s.has_vertices) {
    j["vertices_aligned_with"] =
        s.vertices_aligned_on_their_own ? "own_transform" : "keypoint_transform";
    for (std::size_t k = 0; k < s.fscore_thresholds.size(); ++k) {
      const std::string mm = Fixed(s.fscore_thresholds[k] * 1e3, 0);
      j["f_at_" + mm + "mm"] = s.fscore[k];
      j["f_at_" + mm + "mm_unaligned"] = s.fscore_unaligned[k];
    }
  }
  if (s.accel_per_frame2) {
    j["fps"] = summary.fps;
    j["accel_error_mm_per_frame2"] = s.accel_per_frame2->mean * 1e3;
    j["accel_error_m_per_s2"] = s.accel_per_s2->mean;
  }
  return j;
}

void PrintEvalHand(const EvalHandSummary& summary, FILE* out) {
  const HandEvalSummary& s = summary.eval;
  std::fprintf(out, "hoikit eval hand: %s, %d frames, %d evaluated, %zu failed\n",
               std::string(HandBenchmarkName(summary.format)).c_str(), s.num_frames,
               s.num_evaluated, s.failed_frames.size());
  std::fprintf(out, "PA alignment: %s; AUC over 0-%s mm\n\n",
               PaConventionName(s.pa_convention),
               Fixed(s.keypoints.thresholds.back() * 1e3, 0).c_str());
  PrintRow(out, "metric", "value", "AUC");
  for (const HandError& e : HandErrors(s)) {
    PrintRow(out, e.label, Fixed(e.error->mean * 1e3, 2), Fixed(e.error->auc, 4));
  }
  for (std::size_t k = 0; k < s.fscore_thresholds.size(); ++k) {
    const std::string mm = Fixed(s.fscore_thresholds[k] * 1e3, 0);
    PrintRow(out, "F@" + mm + "mm (aligned)", Fixed(s.fscore[k], 4));
    PrintRow(out, "F@" + mm + "mm (unaligned)", Fixed(s.fscore_unaligned[k], 4));
  }
  if (s.has_vertices && !s.vertices_aligned_on_their_own) {
    std::fprintf(
        out, "  (vertex counts differ: vertices aligned with the keypoint transform)\n");
  }
  if (s.accel_per_frame2) {
    PrintRow(out, "Accel error (mm/frame^2)", Fixed(s.accel_per_frame2->mean * 1e3, 3));
    PrintRow(out, "Accel error (m/s^2)", Fixed(s.accel_per_s2->mean, 3));
  }
}

void PrintEvalHandFailures(const EvalHandSummary& summary, FILE* out) {
  const std::vector<int>& failed = summary.eval.failed_frames;
  for (std::size_t i = 0; i < failed.size() && i < 10; ++i) {
    std::fprintf(out,
                 "hoikit eval hand: frame %d: non-finite prediction, counted as failed\n",
                 failed[i]);
  }
  if (failed.size() > 10) {
    std::fprintf(out, "hoikit eval hand: ... %zu failed frames in all\n", failed.size());
  }
}

namespace {

json MetricsJson(const ObjectMetrics& m) {
  return {{"instances", m.instances},
          {"missing", m.missing},
          {"add_auc", m.add_auc},
          {"adds_auc", m.adds_auc},
          {"add_below_2cm", m.add_below_2cm},
          {"adds_below_2cm", m.adds_below_2cm},
          {"add_s_0_1d", m.add_or_adds_01d},
          {"mean_rotation_error_deg", m.mean_rotation_error * 180.0 / std::numbers::pi},
          {"mean_translation_error_mm", m.mean_translation_error * 1e3}};
}

void PrintMetrics(FILE* out, const std::string& name, const ObjectMetrics& m) {
  std::fprintf(
      out, "  %-8s %6d %6d %9s %9s %9s %9s %9s %8s %8s\n", name.c_str(), m.instances,
      m.missing, Fixed(m.adds_auc * 100, 2).c_str(), Fixed(m.add_auc * 100, 2).c_str(),
      Fixed(m.adds_below_2cm * 100, 2).c_str(), Fixed(m.add_below_2cm * 100, 2).c_str(),
      Fixed(m.add_or_adds_01d * 100, 2).c_str(),
      Fixed(m.mean_rotation_error * 180.0 / std::numbers::pi, 2).c_str(),
      Fixed(m.mean_translation_error * 1e3, 2).c_str());
}

}  // namespace

json EvalObjectJson(const EvalObjectSummary& summary) {
  const ObjectEvalSummary& s = summary.eval;
  json j = MetricsJson(s.all);
  j["failures"] = s.failures;
  for (const auto& [id, m] : s.per_object)
    j["per_object"][std::to_string(id)] = MetricsJson(m);
  return j;
}

void PrintEvalObject(const EvalObjectSummary& summary, FILE* out) {
  const ObjectEvalSummary& s = summary.eval;
  std::fprintf(out,
               "hoikit eval object: %d instances, %d without a finite estimate (AUC as "
               "the YCB-Video toolbox, 0-10 cm)\n\n",
               s.all.instances, s.all.missing);
  std::fprintf(out, "  %-8s %6s %6s %9s %9s %9s %9s %9s %8s %8s\n", "object", "inst",
               "miss", "ADD-S AUC", "ADD AUC", "ADD-S<2cm", "ADD<2cm", "ADD(-S).1D",
               "RE(deg)", "TE(mm)");
  for (const auto& [id, m] : s.per_object) PrintMetrics(out, std::to_string(id), m);
  PrintMetrics(out, "all", s.all);
}

void PrintEvalObjectWarnings(const EvalObjectSummary& summary, FILE* out) {
  const ObjectEvalSummary& s = summary.eval;
  for (std::size_t i = 0; i < s.failures.size() && i < 10; ++i) {
    std::fprintf(out, "hoikit eval object: %s (counted as failed)\n",
                 s.failures[i].c_str());
  }
  for (const int id : s.unknown_objects) {
    std::fprintf(out,
                 "hoikit eval object: estimates of object %d, which has no model or "
                 "ground truth, ignored\n",
                 id);
  }
}

json EvalFieldsJson(const EvalFieldsSummary& summary) {
  json j;
  j["frames"] = summary.frames;
  j["fps"] = summary.fps;
  for (const auto& [name, r] : summary.fields) {
    j["fields"][name] = {
        {"mean_distance_error_mm", r.frames ? r.error_sum / r.frames * 1e3 : 0.0},
        {"accel_error_m_per_s2", r.accel.mean},
        {"evaluated_frames", r.frames},
        {"failed_frames", r.failed}};
  }
  return j;
}

void PrintEvalFields(const EvalFieldsSummary& summary, FILE* out) {
  std::fprintf(out, "hoikit eval fields: %zu frames, acceleration at %s fps (ARCTIC)\n\n",
               summary.frames, Fixed(summary.fps, 1).c_str());
  PrintRow(out, "field", "MDE (mm)", "Acc (m/s^2)");
  for (const auto& [name, r] : summary.fields) {
    PrintRow(out, name, Fixed(r.frames ? r.error_sum / r.frames * 1e3 : NAN, 2),
             Fixed(r.accel.count ? r.accel.mean : NAN, 2));
  }
}

void PrintEvalFieldFailure(const std::string& field, int frame, FILE* out) {
  std::fprintf(out,
               "hoikit eval fields: frame %d field %s: non-finite, counted as failed\n",
               frame, field.c_str());
}

}  // namespace hoikit
