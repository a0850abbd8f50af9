// All hand metrics of a benchmark evaluation in one pass over the frames: MPJPE
// (absolute, root-relative, Procrustes-aligned, HO-3D scale-translation aligned),
// MPVPE and PA-MPVPE, PCK/AUC of each, F-scores before and after alignment, and the
// acceleration errors when the frames form a sequence. Conventions are FreiHAND's
// eval.py / HO-3D's eval.py / DexYCB's hpe_eval.py (see hand_alignment.h,
// point_errors.h, fscore.h, accel_error.h).
//
// A frame whose prediction contains a non-finite value is a failure: it is listed in
// the summary and left out of every average, never averaged in.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "hoikit/metrics/accel_error.h"
#include "hoikit/metrics/hand_alignment.h"
#include "hoikit/metrics/point_errors.h"

namespace hoikit {

// One frame: 21 keypoints in hoikit order (DESIGN.md), and optionally mesh vertices
// (MANO's 778, or any count for a non-MANO mesh). Metres, any common frame.
struct HandFrame {
  Eigen::Matrix3Xd keypoints;
  Eigen::Matrix3Xd vertices;  // 0 columns when absent
};

struct HandEvalOptions {
  PaOptions pa;    // alignment convention (default: FreiHAND's)
  PckOptions pck;  // PCK thresholds (default 0..50 mm, 100 steps)
  std::vector<double> fscore_thresholds = {0.005, 0.015};  // metres
  int root = 0;      // keypoint subtracted for root-relative errors (wrist)
  int bone_end = 9;  // with root, the bone of HO-3D's scale alignment (middle MCP)
  // > 0: the frames are one sequence at this rate; acceleration errors are computed on
  // root-relative keypoints in both conventions. 0: no acceleration errors.
  double fps = 0.0;
  void Check() const;
};

struct HandEvalSummary {
  int num_frames = 0;
  int num_evaluated = 0;
  std::vector<int> failed_frames;  // 0-based frame indices with non-finite predictions
  PaConvention pa_convention = PaConvention::kReflectionAllowed;

  PointErrorSummary keypoints;                    // absolute
  PointErrorSummary keypoints_root_relative;      // wrist subtracted from both
  PointErrorSummary keypoints_pa;                 // after align_w_scale
  PointErrorSummary keypoints_scale_translation;  // after HO-3D's align_sc_tr

  bool has_vertices = false;
  // True when predicted and true vertex counts agree (MANO): vertices are aligned on
  // their own and MPVPE is defined; false: aligned with the keypoint transform and
  // only F-scores are reported, as FreiHAND does.
  bool vertices_aligned_on_their_own = false;
  std::optional<PointErrorSummary> vertices;
  std::optional<PointErrorSummary> vertices_pa;
  std::vector<double> fscore_thresholds;
  std::vector<double> fscore;            // mean over frames, after alignment
  std::vector<double> fscore_unaligned;  // mean over frames, before alignment

  std::optional<AccelErrorSummary> accel_per_frame2;  // VIBE, m/frame^2
  std::optional<AccelErrorSummary> accel_per_s2;      // ARCTIC, m/s^2
};

// Evaluates `pred` against `gt` (same number of frames, 21 keypoints each, and either
// no vertices or vertices in every frame with one count per file). Throws
// hoikit::Error (bad input) naming both numbers when counts disagree, and when the
// ground truth itself is not finite or there are no frames.
HandEvalSummary EvaluateHands(const std::vector<HandFrame>& gt,
                              const std::vector<HandFrame>& pred,
                              const HandEvalOptions& options = {});

}  // namespace hoikit
