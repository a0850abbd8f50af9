#include "hoikit/report/range_report.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

using nlohmann::json;

json RangedFrameJson(const RangedFrame& frame, const std::string& model) {
  json out = {{"frame", frame.frame}, {"t", frame.t}, {"model", model}};
  if (!frame.has_hand) {
    out["distance"] = nullptr;
    out["reason"] = "no_hand";
  } else {
    if (frame.used_keypoints) {
      out["used_keypoints"] = *frame.used_keypoints;
      // Which palm keypoints carried the estimate, and their weights.
      json carried = json::array(), weights = json::object();
      for (int j = 0; j < 5; ++j) {
        const double w = frame.keypoint_weights[j];
        if (w > 0) carried.push_back(kPalmKeypoints[j]);
        weights[std::to_string(kPalmKeypoints[j])] = w;
      }
      out["carried_by"] = carried;
      out["keypoint_weights"] = weights;
      out["layout"] = std::string(LayoutSourceName(frame.layout));
    }
    if (frame.snn_refused) out["snn"] = "refused: outside its calibrated range";
    if (frame.distance) {
      out["distance"] = *frame.distance;
      out["distance_raw"] = frame.distance_raw;
      if (frame.distance_sigma) out["distance_sigma"] = *frame.distance_sigma;
      out["palm_in_cam"] = {frame.palm_in_cam.x(), frame.palm_in_cam.y(),
                            frame.palm_in_cam.z()};
      out["filter_lag_s"] = frame.filter_lag_s;
    } else {
      out["distance"] = nullptr;
      out["reason"] = std::string(RangeStatusName(frame.status));
      out["message"] = std::string(RangeStatusMessage(frame.status));
    }
    if (frame.cursor) out["cursor"] = {frame.cursor->x(), frame.cursor->y()};
  }
  json events = json::array();
  for (const TouchEvent e : frame.events)
    events.push_back(std::string(TouchEventName(e)));
  out["state"] = std::string(TouchStateName(frame.state));
  out["events"] = events;
  return out;
}

void PrintRangeSkippedLine(const Error& error, FILE* out) {
  std::fprintf(out, "hoikit range: %s; line skipped\n", error.what());
}

void PrintRangeStream(const RangeStreamSummary& summary, FILE* out) {
  std::fprintf(out, "hoikit range: %d frames, %d with a distance, %d lines skipped\n",
               summary.frames, summary.ranged, summary.skipped);
}

json RangeCalibrateJson(const RangeCalibrateSummary& summary) {
  const PalmCalibration& s = *summary.calibration.subject;
  json j = {{"out", summary.out.string()},
            {"frames", s.frames},
            {"side", std::string(HandSideName(s.side))},
            {"sigma_m", s.triangle.sigma},
            {"mu_m", s.triangle.mu},
            {"eta_m", s.triangle.eta}};
  if (summary.calibration.paper) {
    const DetectorBias& bias = summary.detector_bias;
    j["snn_degree"] = summary.calibration.paper->snn->degree;
    j["detector_bias"] = {{"contraction_px", bias.contraction_px},
                          {"std_error_px", bias.std_error_px},
                          {"frames", bias.frames},
                          {"hands", bias.hands},
                          {"rejected", bias.rejected}};
  }
  return j;
}

void PrintRangeCalibrate(const RangeCalibrateSummary& summary, FILE* out) {
  const PalmCalibration& s = *summary.calibration.subject;
  std::fprintf(out,
               "%s hand from %d frames: sigma (5-17) %.1f mm, mu (0-17) %.1f mm, "
               "eta (0-5) %.1f mm",
               std::string(HandSideName(s.side)).c_str(), s.frames,
               1e3 * s.triangle.sigma, 1e3 * s.triangle.mu, 1e3 * s.triangle.eta);
  if (summary.calibration.paper) {
    const DetectorBias& bias = summary.detector_bias;
    std::fprintf(out,
                 "; SNN degree %d; detector contraction %.2f ± %.2f px (%d frames, %d "
                 "hands)",
                 summary.calibration.paper->snn->degree, bias.contraction_px,
                 bias.std_error_px, bias.frames, bias.hands);
  } else {
    std::fprintf(out, "; no --fit-keypoints: detector size bias not corrected");
  }
  std::fprintf(out, " -> %s\n", summary.out.c_str());
}

namespace {

constexpr const char* kModelTitles[6] = {
    "model1: traditional similar-triangle ranging [21, 22] with pitch correction",
    "model2: SNN (empirical polynomial) + traditional triangular ranging",
    "model3: SNN + camera-pose ranging (Eq. 7-14)",
    "model4: model3 + hand pose calibration + virtual-hand compensation (Eq. 15-24)",
    "hoikit: robust PnP of the subject's calibrated palm (0, 5, 9, 13, 17), detector "
    "bias removed",
    "limit: efficient unbiased estimator (Cramér-Rao bound of the palm pose, world "
    "landmarks included) on hoikit's frames"};
constexpr const char* kRows[6] = {"model1", "model2", "model3",
                                  "model4", "hoikit", "limit"};

json ErrorsToJson(const ModelErrors& e, bool measured) {
  json j;
  j["mre"] = e.all.Mre();
  j["frames"] = e.all.frames;
  j["coverage"] = e.all.frames + e.all.missing > 0
                      ? double(e.all.frames) / (e.all.frames + e.all.missing)
                      : 0.0;
  for (const auto& [cm, cell] : e.by_distance)
    j["by_distance_cm"][std::to_string(cm)] = cell.Mre();
  for (const char* c : kConditionNames) {
    const auto it = e.by_condition.find(c);
    j["by_condition"][c] = it == e.by_condition.end() ? 0.0 : it->second.Mre();
  }
  for (const auto& [key, cell] : e.by_condition) {
    if (key.find('+') != std::string::npos) j["by_joint_condition"][key] = cell.Mre();
  }
  if (measured) {
    for (const auto& [cm, cells] : e.by_cell) {
      for (const auto& [c, cell] : cells) {
        j["measured_cm"][std::to_string(cm)][c] = 100.0 * cell.MeanMeasured();
      }
    }
  }
  return j;
}

void PrintTable(const char* title, const ModelErrors& e, bool measured, FILE* out) {
  std::fprintf(out, "\n%s\n", title);
  std::fprintf(out, "  %-9s %11s %11s %11s %11s %9s\n", "real(cm)", "indoor", "outdoor",
               "no_occl", "occlusion", "MRE");
  for (const auto& [cm, cells] : e.by_cell) {
    std::fprintf(out, "  %-9d", cm);
    for (const char* c : kConditionNames) {
      const auto it = cells.find(c);
      if (it == cells.end() || it->second.frames == 0) {
        std::fprintf(out, " %11s", "-");
      } else if (measured) {
        std::fprintf(out, " %9.2fcm", 100.0 * it->second.MeanMeasured());
      } else {
        std::fprintf(out, " %10.2f%%", 100.0 * it->second.Mre());
      }
    }
    std::fprintf(out, " %8.2f%%\n", 100.0 * e.by_distance.at(cm).Mre());
  }
  std::fprintf(out, "  %-9s", "MRE");
  for (const char* c : kConditionNames) {
    const auto it = e.by_condition.find(c);
    std::fprintf(out, " %10.2f%%",
                 it == e.by_condition.end() ? 0.0 : 100.0 * it->second.Mre());
  }
  std::fprintf(out, " %8.2f%%   (%d frames, %d without a distance)\n",
               100.0 * e.all.Mre(), e.all.frames, e.all.missing);
}

constexpr const char* kBoundCells[5] = {"all", "indoor", "outdoor", "no_occlusion",
                                        "occlusion"};

json BiasJson(const DetectorBias& b) {
  return {{"contraction_px", b.contraction_px},
          {"std_error_px", b.std_error_px},
          {"frames", b.frames},
          {"hands", b.hands},
          {"rejected", b.rejected}};
}

json BoundCellJson(const BoundCell& c) {
  return {{"frames", c.frames},
          {"without_limit", c.without_limit},
          {"mre", c.Mre()},
          {"mre_std_error", c.MreStdError()},
          {"limit_mean", c.LimitMean()},
          {"limit_median", c.LimitMedian()},
          {"ratio", c.Ratio()}};
}

void PrintBounds(const RangingEvaluation& eval, FILE* out) {
  std::fprintf(out,
               "\nAgainst the limit on each model's own frames (MRE ± standard error; "
               "oracle limit mean, median, MRE / mean; information-matched limit mean, "
               "median, MRE / mean — ranging/information_bound.h):\n");
  std::fprintf(out, "  %-7s %-13s %6s %16s %9s %9s %7s %9s %9s %7s\n", "model",
               "condition", "frames", "MRE", "oracle", "median", "ratio", "info", "median",
               "ratio");
  for (int m = 0; m < 5; ++m) {
    for (const char* c : kBoundCells) {
      const BoundCell* cell = eval.bounds.Find(kRows[m], c);
      const BoundCell* info = eval.info_bounds.Find(kRows[m], c);
      if (cell == nullptr || cell->frames == 0 || info == nullptr) continue;
      std::fprintf(out,
                   "  %-7s %-13s %6d %7.2f ± %4.2f %% %8.2f%% %8.2f%% %6.2fx %8.2f%% "
                   "%8.2f%% %6.2fx\n",
                   kRows[m], c, cell->frames, 100.0 * cell->Mre(),
                   100.0 * cell->MreStdError(), 100.0 * cell->LimitMean(),
                   100.0 * cell->LimitMedian(), cell->Ratio(), 100.0 * info->LimitMean(),
                   100.0 * info->LimitMedian(), info->Ratio());
    }
  }
  std::fprintf(out, "Information-matched limit's terms: calibrated palm scale σ");
  for (double s : eval.scale_rel_std) std::fprintf(out, " %.3f%%", 100.0 * s);
  std::fprintf(out, "; contraction σ");
  for (const auto& [env, s] : eval.contraction_std_px)
    std::fprintf(out, " %s %.3f px", env.c_str(), s);
  std::fprintf(out, "\n");
}

void PrintCoverage(const RangingEvaluation& eval, FILE* out) {
  const auto it = eval.ranged_with_4_palm.find("hoikit");
  const int ranged = it == eval.ranged_with_4_palm.end() ? 0 : it->second;
  std::fprintf(
      out,
      "\nCoverage: hoikit ranged %d of the %d frames with at least 4 usable palm "
      "keypoints (%.1f %%)\n",
      ranged, eval.frames_with_4_palm,
      eval.frames_with_4_palm > 0 ? 100.0 * ranged / eval.frames_with_4_palm : 0.0);
  for (const auto& [model, reasons] : eval.missing) {
    for (const auto& [reason, n] : reasons) {
      std::fprintf(out, "%s: %d frames without a distance (%.1f %% of %d): %s\n",
                   model.c_str(), n, 100.0 * n / std::max(1, eval.test_frames),
                   eval.test_frames, reason.c_str());
    }
  }
}

}  // namespace

json RangeEvalJson(const RangeEvalSummary& summary) {
  const RangingEvaluation& eval = summary.evaluation;
  json j;
  j["session"] = summary.session.string();
  j["test_frames"] = eval.test_frames;
  for (int m = 0; m < 5; ++m) {
    if (const ModelErrors* e = eval.table.Find(kRows[m])) {
      j["models"][kRows[m]] = ErrorsToJson(*e, true);
    }
  }
  if (const ModelErrors* e = eval.table.Find("limit"))
    j["limit"] = ErrorsToJson(*e, false);
  j["missing"] = eval.missing;
  if (eval.paper.snn) {
    json cv = json::array();
    for (double v : eval.paper.snn->cv_rmse_by_degree)
      cv.push_back(std::isfinite(v) ? json(v) : json());
    j["snn"] = {{"degree", eval.paper.snn->degree},
                {"cv_rmse_by_degree_m", cv},
                {"x_min_px", eval.paper.snn->x_min},
                {"x_max_px", eval.paper.snn->x_max}};
  }
  j["detector_bias"] = BiasJson(eval.detector_bias);
  for (const auto& [env, c] : eval.bias_by_environment) {
    j["detector_bias_by_environment"][env] = BiasJson(c.bias);
    j["detector_bias_by_environment"][env]["source"] = c.source;
    if (!c.note.empty()) j["detector_bias_by_environment"][env]["note"] = c.note;
  }
  for (const auto& [model, cells] : eval.bounds.models()) {
    for (const auto& [key, cell] : cells) j["bounds"][model][key] = BoundCellJson(cell);
  }
  for (const auto& [model, cells] : eval.info_bounds.models()) {
    for (const auto& [key, cell] : cells)
      j["info_bounds"][model][key] = BoundCellJson(cell);
  }
  j["info_bound_terms"] = {{"scale_rel_std", eval.scale_rel_std},
                           {"contraction_std_px", eval.contraction_std_px}};
  j["coverage_4_palm_keypoints"] = {{"frames", eval.frames_with_4_palm},
                                    {"ranged", eval.ranged_with_4_palm}};
  j["fusion_rel_sigma"] = {{"snn", eval.paper.snn_rel_sigma},
                           {"triangle", eval.paper.triangle_rel_sigma},
                           {"camera_pose", eval.paper.camera_pose_rel_sigma}};
  return j;
}

void PrintRangeEval(const RangeEvalSummary& summary, FILE* out) {
  const RangingEvaluation& eval = summary.evaluation;
  std::fprintf(out, "hoikit range eval %s: %d test frames", summary.session.c_str(),
               eval.test_frames);
  if (eval.paper.snn) {
    std::fprintf(out, ", SNN degree %d (cross-validated, palm size %.0f-%.0f px)",
                 eval.paper.snn->degree, eval.paper.snn->x_min, eval.paper.snn->x_max);
  }
  for (const auto& [env, c] : eval.bias_by_environment) {
    std::fprintf(out, "\nhoikit's detector-bias correction %s (%s): ", env.c_str(),
                 c.source.c_str());
    if (c.source == "none") {
      std::fprintf(out, "none%s%s", c.note.empty() ? "" : ": ", c.note.c_str());
    } else {
      std::fprintf(out, "contraction %.2f ± %.2f px (%d frames, %d %s)",
                   c.bias.contraction_px, c.bias.std_error_px, c.bias.frames,
                   c.bias.hands, c.source == "fit" ? "hands" : "windows");
    }
  }
  std::fprintf(out,
               "\nMeasured distance (mean, cm) per true distance and condition; MRE = "
               "the floating-touch paper's Eq. 25\n");
  for (int m = 0; m < 6; ++m) {
    if (const ModelErrors* e = eval.table.Find(kRows[m]))
      PrintTable(kModelTitles[m], *e, m < 5, out);
  }
  PrintBounds(eval, out);
  PrintCoverage(eval, out);
}

}  // namespace hoikit
