// hoikit eval hand: hand pose and shape metrics of FreiHAND, HO-3D and DexYCB.
#include <algorithm>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "commands.h"
#include "common.h"
#include "eval_format.h"
#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"
#include "hoikit/metrics/hand_eval.h"

namespace hoikit::cli {
namespace {


struct HandArgs {
  std::string pred, gt, gt_xyz, gt_verts;
  std::string format = "freihand";
  bool json = false;
  bool proper_rotation = false;
  bool allow_other_mesh = false;
  double fps = 0.0;
};

std::vector<HandFrame> ReadGroundTruth(const HandArgs& a) {
  if (!a.gt.empty()) {
    return a.format == "hoikit" ? ReadHoikitHandJson(a.gt)
                                : ReadPredJson(a.gt);
  }
  if (a.gt_xyz.empty()) ThrowUsage("give --gt, or --gt-xyz (and --gt-verts)");
  const std::vector<Eigen::Matrix3Xd> xyz = ReadPointListsJson(a.gt_xyz);
  const std::vector<Eigen::Matrix3Xd> verts =
      a.gt_verts.empty() ? std::vector<Eigen::Matrix3Xd>{}
                         : ReadPointListsJson(a.gt_verts);
  return JoinFrames(xyz, verts, a.gt_xyz + " and " + a.gt_verts);
}

// DexYCB: the ground truth's image ids must all be predicted, and nothing else.
void ReadDexYcb(const HandArgs& a, std::vector<HandFrame>* gt,
                std::vector<HandFrame>* pred) {
  if (a.gt.empty()) ThrowUsage("--format dexycb needs --gt (the same text format, mm)");
  const DexYcbResults g = ReadDexYcbText(a.gt);
  const DexYcbResults p = ReadDexYcbText(a.pred);
  std::map<int, std::size_t> by_id;
  for (std::size_t i = 0; i < p.image_ids.size(); ++i) {
    if (!by_id.emplace(p.image_ids[i], i).second) {
      ThrowBadInput("image id " + std::to_string(p.image_ids[i]) + " appears twice",
                    ErrorLocation(a.pred));
    }
  }
  for (std::size_t i = 0; i < g.image_ids.size(); ++i) {
    const auto it = by_id.find(g.image_ids[i]);
    if (it == by_id.end()) {
      ThrowBadInput("image id " + std::to_string(g.image_ids[i]) +
                        " of the ground truth is not predicted (the prediction has " +
                        std::to_string(p.image_ids.size()) + " ids, the ground truth " +
                        std::to_string(g.image_ids.size()) + ")",
                    ErrorLocation(a.pred));
    }
    gt->push_back({g.keypoints[i], Eigen::Matrix3Xd(3, 0)});
    pred->push_back({p.keypoints[it->second], Eigen::Matrix3Xd(3, 0)});
  }
  if (p.image_ids.size() != g.image_ids.size()) {
    ThrowBadInput("the prediction has " + std::to_string(p.image_ids.size()) +
                      " image ids but the ground truth has " +
                      std::to_string(g.image_ids.size()),
                  ErrorLocation(a.pred));
  }
}

// HO-3D's pred.py refuses keypoints or vertices that all have z > 0 (not OpenGL).
void CheckHo3dFrame(const std::vector<HandFrame>& frames, const std::string& path) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const HandFrame& f = frames[i];
    if (!f.keypoints.allFinite()) continue;
    if ((f.keypoints.row(2).array() > 0).all()) {
      ThrowBadInput(
          "frame " + std::to_string(i) +
              ": every keypoint has z > 0, so it is not in HO-3D's OpenGL frame",
          ErrorLocation(path), "HO-3D files use y up and z backwards (z < 0)");
    }
    return;
  }
}

nlohmann::json Summary(const HandArgs& a, const HandEvalSummary& s) {
  nlohmann::json j;
  j["format"] = a.format;
  j["frames"] = s.num_frames;
  j["evaluated_frames"] = s.num_evaluated;
  j["failed_frame_count"] = s.failed_frames.size();
  j["failed_frames"] = s.failed_frames;
  j["pa_alignment"] = PaConventionName(s.pa_convention);
  auto put = [&](const std::string& name, const PointErrorSummary& e) {
    j[name + "_mm"] = e.mean * 1e3;
    j[name + "_auc"] = e.auc;
  };
  put("mpjpe", s.keypoints);
  put("rr_mpjpe", s.keypoints_root_relative);
  put("pa_mpjpe", s.keypoints_pa);
  put("sc_tr_mpjpe", s.keypoints_scale_translation);
  if (s.vertices) put("mpvpe", *s.vertices);
  if (s.vertices_pa) put("pa_mpvpe", *s.vertices_pa);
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
    j["fps"] = a.fps;
    j["accel_error_mm_per_frame2"] = s.accel_per_frame2->mean * 1e3;
    j["accel_error_m_per_s2"] = s.accel_per_s2->mean;
  }
  return j;
}

void PrintText(const HandArgs& a, const HandEvalSummary& s) {
  std::printf("hoikit eval hand: %s, %d frames, %d evaluated, %zu failed\n",
              a.format.c_str(), s.num_frames, s.num_evaluated, s.failed_frames.size());
  std::printf("PA alignment: %s; AUC over 0-%s mm\n\n",
              PaConventionName(s.pa_convention),
              Fixed(s.keypoints.thresholds.back() * 1e3, 0).c_str());
  PrintRow("metric", "value", "AUC");
  auto row = [](const std::string& name, const PointErrorSummary& e) {
    PrintRow(name, Fixed(e.mean * 1e3, 2), Fixed(e.auc, 4));
  };
  row("MPJPE (mm)", s.keypoints);
  row("MPJPE root-relative (mm)", s.keypoints_root_relative);
  row("PA-MPJPE (mm)", s.keypoints_pa);
  row("MPJPE scale-transl. (mm)", s.keypoints_scale_translation);
  if (s.vertices) row("MPVPE (mm)", *s.vertices);
  if (s.vertices_pa) row("PA-MPVPE (mm)", *s.vertices_pa);
  for (std::size_t k = 0; k < s.fscore_thresholds.size(); ++k) {
    const std::string mm = Fixed(s.fscore_thresholds[k] * 1e3, 0);
    PrintRow("F@" + mm + "mm (aligned)", Fixed(s.fscore[k], 4));
    PrintRow("F@" + mm + "mm (unaligned)", Fixed(s.fscore_unaligned[k], 4));
  }
  if (s.has_vertices && !s.vertices_aligned_on_their_own) {
    std::printf(
        "  (vertex counts differ: vertices aligned with the keypoint transform)\n");
  }
  if (s.accel_per_frame2) {
    PrintRow("Accel error (mm/frame^2)", Fixed(s.accel_per_frame2->mean * 1e3, 3));
    PrintRow("Accel error (m/s^2)", Fixed(s.accel_per_s2->mean, 3));
  }
}

int Run(const HandArgs& a) {
  std::vector<HandFrame> gt, pred;
  HandEvalOptions options;
  options.pa.convention = a.proper_rotation ? PaConvention::kProperRotation
                                            : PaConvention::kReflectionAllowed;
  options.fps = a.fps;
  if (a.format == "dexycb") {
    ReadDexYcb(a, &gt, &pred);
    options.pa.norm_epsilon = 1e-11;  // the reference adds 1e-8 to norms in millimetres
  } else {
    gt = ReadGroundTruth(a);
    pred = a.format == "hoikit" ? ReadHoikitHandJson(a.pred)
                                : ReadPredJson(a.pred);
    if (a.format == "ho3d") {
      CheckHo3dFrame(pred, a.pred);
      Ho3dToHoikit(&gt);
      Ho3dToHoikit(&pred);
    }
  }
  if (!gt.empty() && !pred.empty() && gt[0].vertices.cols() > 0 &&
      pred[0].vertices.cols() > 0 && gt[0].vertices.cols() != pred[0].vertices.cols() &&
      !a.allow_other_mesh) {
    ThrowBadInput("the prediction has " + std::to_string(pred[0].vertices.cols()) +
                      " vertices per frame but the ground truth has " +
                      std::to_string(gt[0].vertices.cols()),
                  ErrorLocation(a.pred),
                  "--allow-other-mesh evaluates a non-MANO mesh by F-scores only, as "
                  "FreiHAND does");
  }
  const HandEvalSummary s = EvaluateHands(gt, pred, options);
  for (std::size_t i = 0; i < s.failed_frames.size() && i < 10; ++i) {
    std::fprintf(stderr,
                 "hoikit eval hand: frame %d: non-finite prediction, counted as failed\n",
                 s.failed_frames[i]);
  }
  if (s.failed_frames.size() > 10) {
    std::fprintf(stderr, "hoikit eval hand: ... %zu failed frames in all\n",
                 s.failed_frames.size());
  }
  if (s.num_evaluated == 0)
    ThrowBadInput("no frame could be evaluated", ErrorLocation(a.pred));
  if (a.json) {
    std::printf("%s\n", Summary(a, s).dump(2).c_str());
  } else {
    PrintText(a, s);
  }
  return 0;
}

}  // namespace

void AddEvalHand(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "hand", "Hand keypoint and mesh metrics: MPJPE, PA-MPJPE, PA-MPVPE, AUC, F@5/F@15");
  auto a = std::make_shared<HandArgs>();
  sub->add_option("--pred", a->pred,
                  "Predictions (pred.json, DexYCB text or hoikit JSON)")
      ->required();
  sub->add_option("--gt", a->gt, "Ground truth shaped like the predictions");
  sub->add_option("--gt-xyz", a->gt_xyz,
                  "FreiHAND/HO-3D evaluation_xyz.json (instead of --gt)");
  sub->add_option("--gt-verts", a->gt_verts, "FreiHAND/HO-3D evaluation_verts.json");
  sub->add_option("--format", a->format, "freihand | ho3d | dexycb | hoikit")
      ->check(CLI::IsMember({"freihand", "ho3d", "dexycb", "hoikit"}));
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout");
  sub->add_flag(
      "--proper-rotation", a->proper_rotation,
      "PA alignment with det(R) = +1 (default: FreiHAND's, reflections allowed)");
  sub->add_flag("--allow-other-mesh", a->allow_other_mesh,
                "Accept a non-MANO vertex count (F-scores only, as FreiHAND)");
  sub->add_option("--fps", a->fps,
                  "Frames form one sequence at this rate: acceleration errors")
      ->check(CLI::NonNegativeNumber);
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
