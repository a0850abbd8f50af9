#include "hoikit/pipeline/eval_hand_stage.h"

#include <fmt/format.h>

#include <exception>
#include <map>
#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"
#include "hoikit/io/hands/hand_fit_jsonl.h"
#include "hoikit/io/hands/multiview_truth.h"
#include "hoikit/pipeline/hand_fit_truth.h"

namespace hoikit {
namespace {

std::vector<HandFrame> ReadGroundTruth(const EvalHandPaths& paths, HandBenchmark format) {
  if (!paths.gt.empty()) {
    return format == HandBenchmark::kHoikit ? ReadHoikitHandJson(paths.gt.string())
                                            : ReadPredJson(paths.gt.string());
  }
  if (paths.gt_xyz.empty()) ThrowUsage("give --gt, or --gt-xyz (and --gt-verts)");
  std::vector<Eigen::Matrix3Xd> xyz = ReadPointListsJson(paths.gt_xyz.string());
  std::vector<Eigen::Matrix3Xd> verts = paths.gt_verts.empty()
                                            ? std::vector<Eigen::Matrix3Xd>{}
                                            : ReadPointListsJson(paths.gt_verts.string());
  return JoinFrames(std::move(xyz), std::move(verts),
                    paths.gt_xyz.string() + " and " + paths.gt_verts.string());
}

// The ground truth and the predictions of a JSON benchmark, read on two threads when
// --threads allows (each file is parsed on one; FreiHAND's 1.8 GB in about half the
// time). When both fail, the ground truth's error is the one reported, as when they
// are read one after the other.
void ReadJsonBenchmark(const EvalHandPaths& paths, HandBenchmark format,
                       std::vector<HandFrame>* gt, std::vector<HandFrame>* pred) {
  std::exception_ptr failed[2];
  ParallelFor(0, 2, [&](std::size_t k) {
    try {
      if (k == 0) {
        *gt = ReadGroundTruth(paths, format);
      } else {
        *pred = format == HandBenchmark::kHoikit ? ReadHoikitHandJson(paths.pred.string())
                                                 : ReadPredJson(paths.pred.string());
      }
    } catch (...) {
      failed[k] = std::current_exception();
    }
  });
  for (const std::exception_ptr& e : failed) {
    if (e) std::rethrow_exception(e);
  }
}

// DexYCB: the ground truth's image ids must all be predicted, and nothing else.
void ReadDexYcb(const EvalHandPaths& paths, std::vector<HandFrame>* gt,
                std::vector<HandFrame>* pred) {
  if (paths.gt.empty())
    ThrowUsage("--format dexycb needs --gt (the same text format, mm)");
  const std::string pred_path = paths.pred.string();
  const DexYcbResults g = ReadDexYcbText(paths.gt.string());
  const DexYcbResults p = ReadDexYcbText(pred_path);
  std::map<int, std::size_t> by_id;
  for (std::size_t i = 0; i < p.image_ids.size(); ++i) {
    if (!by_id.emplace(p.image_ids[i], i).second) {
      ThrowBadInput("image id " + std::to_string(p.image_ids[i]) + " appears twice",
                    ErrorLocation(pred_path));
    }
  }
  for (std::size_t i = 0; i < g.image_ids.size(); ++i) {
    const auto it = by_id.find(g.image_ids[i]);
    if (it == by_id.end()) {
      ThrowBadInput("image id " + std::to_string(g.image_ids[i]) +
                        " of the ground truth is not predicted (the prediction has " +
                        std::to_string(p.image_ids.size()) + " ids, the ground truth " +
                        std::to_string(g.image_ids.size()) + ")",
                    ErrorLocation(pred_path));
    }
    gt->push_back({g.keypoints[i], Eigen::Matrix3Xd(3, 0)});
    pred->push_back({p.keypoints[it->second], Eigen::Matrix3Xd(3, 0)});
  }
  if (p.image_ids.size() != g.image_ids.size()) {
    ThrowBadInput("the prediction has " + std::to_string(p.image_ids.size()) +
                      " image ids but the ground truth has " +
                      std::to_string(g.image_ids.size()),
                  ErrorLocation(pred_path));
  }
}

// HO-3D's pred.py refuses keypoints or vertices that all have z > 0 (not OpenGL): the
// first finite frame decides.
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

// hand-fit: the fitted hands of hands fit's output against the session's truth.
void ReadHandFit(const EvalHandPaths& paths, const EvalHandOptions& options,
                 std::vector<HandFrame>* gt, std::vector<HandFrame>* pred) {
  if (paths.gt.empty()) {
    ThrowUsage("--format hand-fit needs --gt SESSION (the simulated session's folder)");
  }
  if (!HasMultiviewTruth(paths.gt)) {
    ThrowBadInput("no ground truth (ground_truth/cameras.csv) in this session",
                  ErrorLocation(paths.gt.string()),
                  "--gt names a session written by hoikit simulate hands-multiview");
  }
  const std::vector<FittedRow> rows = ReadHandFitJsonl(paths.pred);
  HandFitTruthPairs pairs = PairHandFitsWithTruth(
      rows, paths.gt, LoadHandModels(options.hand_models), paths.pred.string());
  if (pairs.gt.empty()) {
    ThrowBadInput("no fitted hand falls on a true frame of " + paths.gt.string(),
                  ErrorLocation(paths.pred.string()));
  }
  *gt = std::move(pairs.gt);
  *pred = std::move(pairs.pred);
}

}  // namespace

std::string_view HandBenchmarkName(HandBenchmark format) {
  switch (format) {
    case HandBenchmark::kFreiHand:
      return "freihand";
    case HandBenchmark::kHo3d:
      return "ho3d";
    case HandBenchmark::kDexYcb:
      return "dexycb";
    case HandBenchmark::kHoikit:
      return "hoikit";
    case HandBenchmark::kHandFit:
      return "hand-fit";
  }
  return "?";
}

void EvalHandOptions::Check() const {
  HOIKIT_CHECK_OPTION(EvalHandOptions, fps, fps >= 0.0);
  // A hand fit interleaves the hands of a row: its frames are not one sequence.
  const bool fps_with_hand_fit = format == HandBenchmark::kHandFit && fps > 0.0;
  HOIKIT_CHECK_OPTION(EvalHandOptions, fps, !fps_with_hand_fit);
}

std::string EvalHandSummary::BriefReport() const {
  const HandEvalSummary& s = eval;
  std::string text = fmt::format(
      "Eval hand ({}): {} frames, {} evaluated, {} failed; MPJPE {:.2f} mm (AUC {:.4f}), "
      "PA-MPJPE {:.2f} mm (AUC {:.4f}), PA alignment {}",
      HandBenchmarkName(format), s.num_frames, s.num_evaluated, s.failed_frames.size(),
      s.keypoints.mean * 1e3, s.keypoints.auc, s.keypoints_pa.mean * 1e3,
      s.keypoints_pa.auc, PaConventionName(s.pa_convention));
  if (s.vertices_pa)
    text += fmt::format(", PA-MPVPE {:.2f} mm", s.vertices_pa->mean * 1e3);
  for (std::size_t k = 0; k < s.fscore_thresholds.size(); ++k) {
    text += fmt::format(", F@{:.0f}mm {:.4f}", s.fscore_thresholds[k] * 1e3, s.fscore[k]);
  }
  return text + ".";
}

EvalHandSummary EvaluateHandFiles(const EvalHandPaths& paths,
                                  const EvalHandOptions& options) {
  options.Check();
  const std::string pred_path = paths.pred.string();
  std::vector<HandFrame> gt, pred;
  HandEvalOptions eval_options;
  eval_options.pa.convention = options.proper_rotation ? PaConvention::kProperRotation
                                                       : PaConvention::kReflectionAllowed;
  eval_options.fps = options.fps;
  if (options.format == HandBenchmark::kHandFit) {
    ReadHandFit(paths, options, &gt, &pred);
  } else if (options.format == HandBenchmark::kDexYcb) {
    ReadDexYcb(paths, &gt, &pred);
    eval_options.pa.norm_epsilon = 1e-11;  // the reference adds 1e-8 to norms in mm
  } else {
    ReadJsonBenchmark(paths, options.format, &gt, &pred);
    if (options.format == HandBenchmark::kHo3d) {
      CheckHo3dFrame(pred, pred_path);
      Ho3dToHoikit(&gt);
      Ho3dToHoikit(&pred);
    }
  }
  if (!gt.empty() && !pred.empty() && gt[0].vertices.cols() > 0 &&
      pred[0].vertices.cols() > 0 && gt[0].vertices.cols() != pred[0].vertices.cols() &&
      !options.allow_other_mesh) {
    ThrowBadInput("the prediction has " + std::to_string(pred[0].vertices.cols()) +
                      " vertices per frame but the ground truth has " +
                      std::to_string(gt[0].vertices.cols()),
                  ErrorLocation(pred_path),
                  "--allow-other-mesh evaluates a non-MANO mesh by F-scores only, as "
                  "FreiHAND does");
  }
  EvalHandSummary summary;
  summary.format = options.format;
  summary.fps = options.fps;
  summary.eval = EvaluateHands(gt, pred, eval_options);
  return summary;
}

}  // namespace hoikit
