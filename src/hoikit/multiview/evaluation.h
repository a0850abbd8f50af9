// Triangulation measured against ground truth: MPJPE of the robust result
// and of the oracle (the same refinement on the true inlier set: the limit any outlier
// rejection can reach), and how well the validity flags separate gross errors from
// good detections.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/multiview/refine_point.h"

namespace hoikit {

struct TriangulationTruth {
  // Per batch point: the true position (rig frame, metres), or nullopt when unknown.
  std::vector<std::optional<Eigen::Vector3d>> points;
  // Per batch observation (PointBatch::observations order): true for a gross error.
  std::vector<bool> gross;
};

struct TriangulationEvaluation {
  // Points with truth that both the method and the oracle (at least two good views)
  // triangulated; MPJPE is the mean 3D distance over them, millimetres.
  int num_points = 0;
  double mpjpe_mm = 0.0;
  double oracle_mpjpe_mm = 0.0;
  // Points with truth and at least two good views that the method left missing.
  int num_missing = 0;
  // Valid observations / all observations.
  double valid_fraction = 0.0;
  // Gross-error observations marked invalid / gross-error observations.
  double outlier_rejection = 0.0;
  // Good observations marked invalid / good observations.
  double false_rejection = 0.0;
  long num_gross = 0;
  long num_good = 0;
};

// Throws hoikit::Error (kInternal) when truth does not have the batch's sizes.
TriangulationEvaluation EvaluateTriangulation(const ViewSet& views,
                                              const PointBatch& batch,
                                              const BatchTriangulation& result,
                                              const TriangulationTruth& truth,
                                              const PointRefinementOptions& refinement);

}  // namespace hoikit
