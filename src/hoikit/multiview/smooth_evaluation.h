// The smooth triangulation (smooth_triangulation.h) measured against ground truth:
// the refined points on exactly the points the per-frame triangulation had (so the
// MPJPE compares with the per-frame MPJPE and the oracle's on the same set), the filled
// points apart, and the constant edge lengths against the true ones.
#pragma once

#include "hoikit/multiview/evaluation.h"
#include "hoikit/multiview/smooth_triangulation.h"

namespace hoikit {

struct SmoothEvaluation {
  // The refined (measured) points: MPJPE, the oracle's on the same points, validity.
  TriangulationEvaluation refined;
  // Filled points that have a true position, and their mean 3D error, millimetres.
  int filled_points = 0;
  double filled_mpjpe_mm = 0.0;
  // Mean |estimated - true| over the edges of every track, millimetres; the true length
  // is the median over the track's frames of the true keypoints' distance.
  int edges = 0;
  double edge_length_error_mm = 0.0;
};

// `truth` as for EvaluateTriangulation on hands.batch. Throws Error(kInternal) when the
// sizes do not match.
SmoothEvaluation EvaluateSmoothTriangulation(const ViewSet& views, const HandBatch& hands,
                                             const SmoothTriangulation& smooth,
                                             const TriangulationTruth& truth,
                                             const PointRefinementOptions& refinement,
                                             bool palm_edges);

}  // namespace hoikit
