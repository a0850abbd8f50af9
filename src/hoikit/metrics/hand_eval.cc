#include "hoikit/metrics/hand_eval.h"

#include <algorithm>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/metrics/fscore.h"
#include "hoikit/metrics/nearest_neighbor.h"

namespace hoikit {
namespace {

constexpr int kNumKeypoints = 21;

// Accumulators of one chunk of frames. Chunks are fixed by the frame count, not by the
// thread count, so the result does not depend on --threads.
struct Partial {
  Partial(int num_vertices, const PckOptions& pck, std::size_t num_thresholds)
      : abs(kNumKeypoints, pck),
        rr(kNumKeypoints, pck),
        pa(kNumKeypoints, pck),
        sc_tr(kNumKeypoints, pck),
        mesh(num_vertices, pck),
        mesh_pa(num_vertices, pck),
        fscore(num_thresholds, 0.0),
        fscore_unaligned(num_thresholds, 0.0) {}
  PointErrorAccumulator abs, rr, pa, sc_tr, mesh, mesh_pa;
  std::vector<double> fscore, fscore_unaligned;
  std::vector<int> failed;
};

bool AllFinite(const HandFrame& f) {
  return f.keypoints.allFinite() && f.vertices.allFinite();
}

void CheckShapes(const std::vector<HandFrame>& gt, const std::vector<HandFrame>& pred) {
  if (gt.empty()) ThrowBadInput("the ground truth has no frames");
  if (pred.empty()) ThrowBadInput("the prediction has no frames");
  if (gt.size() != pred.size()) {
    ThrowBadInput("the prediction has " + std::to_string(pred.size()) +
                  " frames but the ground truth has " + std::to_string(gt.size()));
  }
  const Eigen::Index gt_verts = gt[0].vertices.cols();
  const Eigen::Index pred_verts = pred[0].vertices.cols();
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const std::string frame = "frame " + std::to_string(i);
    if (gt[i].keypoints.cols() != kNumKeypoints) {
      ThrowBadInput(frame + ": the ground truth has " +
                    std::to_string(gt[i].keypoints.cols()) + " keypoints, expected 21");
    }
    if (pred[i].keypoints.cols() != kNumKeypoints) {
      ThrowBadInput(frame + ": the prediction has " +
                    std::to_string(pred[i].keypoints.cols()) + " keypoints, expected 21");
    }
    if (gt[i].vertices.cols() != gt_verts) {
      ThrowBadInput(frame + ": the ground truth has " +
                    std::to_string(gt[i].vertices.cols()) + " vertices, frame 0 has " +
                    std::to_string(gt_verts));
    }
    if (pred[i].vertices.cols() != pred_verts) {
      ThrowBadInput(frame + ": the prediction has " +
                    std::to_string(pred[i].vertices.cols()) + " vertices, frame 0 has " +
                    std::to_string(pred_verts));
    }
    if (!AllFinite(gt[i])) ThrowBadInput(frame + ": the ground truth is not finite");
  }
  if ((gt_verts == 0) != (pred_verts == 0)) {
    ThrowBadInput("the prediction has " + std::to_string(pred_verts) +
                  " vertices per frame but the ground truth has " +
                  std::to_string(gt_verts));
  }
}

void EvaluateFrame(const HandFrame& gt, const HandFrame& pred,
                   const HandEvalOptions& options, bool mesh_on_its_own, Partial* out) {
  const Eigen::Matrix3Xd& kg = gt.keypoints;
  const Eigen::Matrix3Xd& kp = pred.keypoints;
  out->abs.AddPoints(kg, kp);
  const Eigen::Matrix3Xd kg_rr = kg.colwise() - kg.col(options.root);
  const Eigen::Matrix3Xd kp_rr = kp.colwise() - kp.col(options.root);
  out->rr.AddPoints(kg_rr, kp_rr);
  const PaTransform kt = EstimatePaTransform(kg, kp, options.pa);
  out->pa.AddPoints(kg, ApplyPaTransform(kt, kp));
  out->sc_tr.AddPoints(kg, AlignScaleTranslation(kg, kp, options.root, options.bone_end));

  if (gt.vertices.cols() == 0) return;
  const Eigen::Matrix3Xd& vg = gt.vertices;
  const Eigen::Matrix3Xd& vp = pred.vertices;
  Eigen::Matrix3Xd vp_aligned;
  if (mesh_on_its_own) {
    out->mesh.AddPoints(vg, vp);
    vp_aligned = AlignPa(vg, vp, options.pa);
    out->mesh_pa.AddPoints(vg, vp_aligned);
  } else {
    vp_aligned = AlignByKeypointTransform(kt, vp);
  }
  const PointIndex gt_index(vg);
  const PointIndex pred_index(vp);
  const PointIndex aligned_index(vp_aligned);
  const std::vector<FScore> f =
      FScores(vg, gt_index, vp, pred_index, options.fscore_thresholds);
  const std::vector<FScore> fa =
      FScores(vg, gt_index, vp_aligned, aligned_index, options.fscore_thresholds);
  for (std::size_t k = 0; k < f.size(); ++k) {
    out->fscore_unaligned[k] += f[k].fscore;
    out->fscore[k] += fa[k].fscore;
  }
}

}  // namespace

void HandEvalOptions::Check() const {
  pck.Check();
  pa.Check();
  HOIKIT_CHECK_OPTION(HandEvalOptions, root, root >= 0 && root < kNumKeypoints);
  HOIKIT_CHECK_OPTION(HandEvalOptions, bone_end,
                      bone_end >= 0 && bone_end < kNumKeypoints && bone_end != root);
  HOIKIT_CHECK_OPTION(HandEvalOptions, fps, fps >= 0.0);
  for (const double t : fscore_thresholds) {
    HOIKIT_CHECK_OPTION(HandEvalOptions, t, t > 0.0);
  }
}

HandEvalSummary EvaluateHands(const std::vector<HandFrame>& gt,
                              const std::vector<HandFrame>& pred,
                              const HandEvalOptions& options) {
  options.Check();
  CheckShapes(gt, pred);
  const std::size_t n = gt.size();
  const int num_vertices = static_cast<int>(gt[0].vertices.cols());
  const bool has_vertices = num_vertices > 0;
  const bool on_its_own = has_vertices && pred[0].vertices.cols() == num_vertices;
  const std::size_t nt = options.fscore_thresholds.size();

  const std::size_t num_chunks = std::min<std::size_t>(n, 32);
  std::vector<Partial> partials;
  partials.reserve(num_chunks);
  for (std::size_t c = 0; c < num_chunks; ++c) {
    partials.emplace_back(on_its_own ? num_vertices : 0, options.pck, nt);
  }
  ParallelFor(0, num_chunks, [&](std::size_t c) {
    const std::size_t begin = n * c / num_chunks, end = n * (c + 1) / num_chunks;
    for (std::size_t i = begin; i < end; ++i) {
      if (!AllFinite(pred[i])) {
        partials[c].failed.push_back(static_cast<int>(i));
        continue;
      }
      EvaluateFrame(gt[i], pred[i], options, on_its_own, &partials[c]);
    }
  });

  Partial total(on_its_own ? num_vertices : 0, options.pck, nt);
  for (const Partial& p : partials) {
    total.abs.Merge(p.abs);
    total.rr.Merge(p.rr);
    total.pa.Merge(p.pa);
    total.sc_tr.Merge(p.sc_tr);
    total.mesh.Merge(p.mesh);
    total.mesh_pa.Merge(p.mesh_pa);
    for (std::size_t k = 0; k < nt; ++k) {
      total.fscore[k] += p.fscore[k];
      total.fscore_unaligned[k] += p.fscore_unaligned[k];
    }
    total.failed.insert(total.failed.end(), p.failed.begin(), p.failed.end());
  }

  HandEvalSummary s;
  s.num_frames = static_cast<int>(n);
  s.num_evaluated = total.abs.num_frames();
  s.failed_frames = total.failed;
  s.pa_convention = options.pa.convention;
  s.keypoints = total.abs.Summarise();
  s.keypoints_root_relative = total.rr.Summarise();
  s.keypoints_pa = total.pa.Summarise();
  s.keypoints_scale_translation = total.sc_tr.Summarise();
  s.has_vertices = has_vertices;
  s.vertices_aligned_on_their_own = on_its_own;
  if (on_its_own) {
    s.vertices = total.mesh.Summarise();
    s.vertices_pa = total.mesh_pa.Summarise();
  }
  if (has_vertices) {
    s.fscore_thresholds = options.fscore_thresholds;
    for (std::size_t k = 0; k < nt; ++k) {
      const double denom = s.num_evaluated > 0 ? s.num_evaluated : 1;
      s.fscore.push_back(total.fscore[k] / denom);
      s.fscore_unaligned.push_back(total.fscore_unaligned[k] / denom);
    }
  }

  if (options.fps > 0.0) {
    std::vector<Eigen::Matrix3Xd> g(n), p(n);
    std::vector<bool> valid(n, true);
    for (const int i : s.failed_frames) valid[i] = false;
    for (std::size_t i = 0; i < n; ++i) {
      g[i] = gt[i].keypoints.colwise() - gt[i].keypoints.col(options.root);
      p[i] = valid[i] ? Eigen::Matrix3Xd(pred[i].keypoints.colwise() -
                                         pred[i].keypoints.col(options.root))
                      : Eigen::Matrix3Xd::Zero(3, kNumKeypoints);
    }
    s.accel_per_frame2 = AccelError(g, p, valid, 0.0);
    s.accel_per_s2 = AccelError(g, p, valid, options.fps);
  }
  return s;
}

}  // namespace hoikit
