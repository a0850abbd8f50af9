// hoikit range eval DIR: every ranging model against the ground truth of a hands-mono
// session, MRE (seed 000 Eq. 25) per distance and condition in the layout of Tables
// 2-4, and the physical limit (Cramér-Rao bound of the palm pose).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "hoikit/pipeline/simulate_hands_mono_stage.h"

namespace hoikit::cli {
namespace {

using nlohmann::json;

constexpr const char* kModelTitles[6] = {
    "model1: traditional similar-triangle ranging [21, 22] with pitch correction",
    "model2: SNN (empirical polynomial) + traditional triangular ranging",
    "model3: SNN + camera-pose ranging (Eq. 7-14)",
    "model4: model3 + hand pose calibration + virtual-hand compensation (Eq. 15-24)",
    "hoikit: robust PnP of the subject's calibrated palm (0, 5, 9, 13, 17), detector "
    "bias removed",
    "limit: efficient unbiased estimator (Cramér-Rao bound of the palm pose)"};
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

void PrintTable(const char* title, const ModelErrors& e, bool measured) {
  std::printf("\n%s\n", title);
  std::printf("  %-9s %11s %11s %11s %11s %9s\n", "real(cm)", "indoor", "outdoor",
              "no_occl", "occlusion", "MRE");
  for (const auto& [cm, cells] : e.by_cell) {
    std::printf("  %-9d", cm);
    for (const char* c : kConditionNames) {
      const auto it = cells.find(c);
      if (it == cells.end() || it->second.frames == 0) {
        std::printf(" %11s", "-");
      } else if (measured) {
        std::printf(" %9.2fcm", 100.0 * it->second.MeanMeasured());
      } else {
        std::printf(" %10.2f%%", 100.0 * it->second.Mre());
      }
    }
    std::printf(" %8.2f%%\n", 100.0 * e.by_distance.at(cm).Mre());
  }
  std::printf("  %-9s", "MRE");
  for (const char* c : kConditionNames) {
    const auto it = e.by_condition.find(c);
    std::printf(" %10.2f%%", it == e.by_condition.end() ? 0.0 : 100.0 * it->second.Mre());
  }
  std::printf(" %8.2f%%   (%d frames, %d without a distance)\n", 100.0 * e.all.Mre(),
              e.all.frames, e.all.missing);
}

}  // namespace

void AddRangeEval(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "eval", "MRE of model1-4, hoikit and the physical limit on a hands-mono session");
  struct Flags {
    std::string dir;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("DIR", f->dir, "Session folder (hoikit simulate hands-mono --out DIR)")
      ->required();
  sub->add_flag("--json", f->json, "Print the summary as JSON");
  sub->callback([action, f] {
    *action = [f] {
      const RangingDataset data = ReadHandsMonoDataset(f->dir);
      const RangingEvaluation eval = EvaluateRanging(data);
      if (f->json) {
        json j;
        j["session"] = f->dir;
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
        j["detector_bias"] = {{"contraction_px", eval.detector_bias.contraction_px},
                              {"std_error_px", eval.detector_bias.std_error_px},
                              {"frames", eval.detector_bias.frames},
                              {"hands", eval.detector_bias.hands},
                              {"rejected", eval.detector_bias.rejected}};
        j["fusion_rel_sigma"] = {{"snn", eval.paper.snn_rel_sigma},
                                 {"triangle", eval.paper.triangle_rel_sigma},
                                 {"camera_pose", eval.paper.camera_pose_rel_sigma}};
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
      }
      std::printf("hoikit range eval %s: %d test frames", f->dir.c_str(),
                  eval.test_frames);
      if (eval.paper.snn) {
        std::printf(", SNN degree %d (cross-validated, palm size %.0f-%.0f px)",
                    eval.paper.snn->degree, eval.paper.snn->x_min, eval.paper.snn->x_max);
      }
      std::printf(
          "\nhoikit's detector-bias correction (learned on the fit frames): "
          "contraction %.2f ± %.2f px (%d frames, %d hands)",
          eval.detector_bias.contraction_px, eval.detector_bias.std_error_px,
          eval.detector_bias.frames, eval.detector_bias.hands);
      std::printf(
          "\nMeasured distance (mean, cm) per true distance and condition; MRE = "
          "seed 000 Eq. 25\n");
      for (int m = 0; m < 6; ++m) {
        if (const ModelErrors* e = eval.table.Find(kRows[m]))
          PrintTable(kModelTitles[m], *e, m < 5);
      }
      for (const auto& [model, reasons] : eval.missing) {
        for (const auto& [reason, n] : reasons) {
          std::printf("%s: %d frames without a distance: %s\n", model.c_str(), n,
                      reason.c_str());
        }
      }
      return 0;
    };
  });
}

}  // namespace hoikit::cli
