// The eval hand stage (`hoikit eval hand`): hand pose and shape metrics of FreiHAND,
// HO-3D and DexYCB (metrics/hand_eval.h) on prediction and ground-truth files
// (io/benchmarks/eval_hand_files.h), numerically equal to each benchmark's own
// evaluation code.
//  - FreiHAND / HO-3D: pred.json against a pred.json-shaped ground truth, or against
//    evaluation_xyz.json (and evaluation_verts.json). HO-3D files are converted from
//    OpenGL's frame and MANO's joint order; a prediction whose keypoints all have
//    z > 0 is refused, as HO-3D's pred.py does.
//  - DexYCB: result texts; every image id of the ground truth must be predicted, and
//    nothing else. Norms get DexYCB's epsilon (1e-8 mm).
//  - hoikit's JSON for both.
//  - hand-fit: the output of `hoikit hands fit` (hands/hand_fit.jsonl) against the
//    ground truth of a synthetic session (--gt SESSION: ground_truth/, paired by
//    pipeline/hand_fit_truth.h); one frame per fitted hand, with vertices when the
//    session has mesh truth of the fitting model (hand_models).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "hoikit/metrics/hand_eval.h"

namespace hoikit {

enum class HandBenchmark { kFreiHand, kHo3d, kDexYcb, kHoikit, kHandFit };
std::string_view HandBenchmarkName(HandBenchmark format);  // "freihand", "ho3d", ...

struct EvalHandOptions {
  HandBenchmark format = HandBenchmark::kFreiHand;
  // PA alignment with det(R) = +1 instead of FreiHAND's (reflections allowed).
  bool proper_rotation = false;
  // Accept predicted meshes whose vertex count differs from the truth's (F-scores
  // only, as FreiHAND does).
  bool allow_other_mesh = false;
  // > 0: the frames are one sequence at this rate (acceleration errors).
  double fps = 0.0;
  // kHandFit: the models that posed the fitted meshes (.hkm; empty: the stand-in).
  std::array<std::filesystem::path, 2> hand_models;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct EvalHandPaths {
  std::filesystem::path pred;
  std::filesystem::path gt;        // shaped like the predictions (hand-fit: SESSION)
  std::filesystem::path gt_xyz;    // instead of gt: evaluation_xyz.json
  std::filesystem::path gt_verts;  // with gt_xyz: evaluation_verts.json (optional)
};

struct EvalHandSummary {
  HandBenchmark format = HandBenchmark::kFreiHand;
  double fps = 0.0;
  HandEvalSummary eval;  // failed_frames: predictions that were not finite

  // One paragraph: frames evaluated and failed, MPJPE, PA-MPJPE and their AUCs, and
  // PA-MPVPE and F-scores when there are vertices.
  std::string BriefReport() const;
};

// Throws hoikit::Error (kUsage) without a ground truth, (kBadInput) for files that do
// not match (image ids, frame counts, vertex counts, HO-3D's frame).
EvalHandSummary EvaluateHandFiles(const EvalHandPaths& paths,
                                  const EvalHandOptions& options);

}  // namespace hoikit
