#include "hoikit/multiview/evaluation.h"

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"

namespace hoikit {

TriangulationEvaluation EvaluateTriangulation(const ViewSet& views,
                                              const PointBatch& batch,
                                              const BatchTriangulation& result,
                                              const TriangulationTruth& truth,
                                              const PointRefinementOptions& refinement) {
  const std::size_t num_points = batch.num_points();
  if (truth.points.size() != num_points || result.points.size() != num_points ||
      truth.gross.size() != batch.observations.size()) {
    throw Error(ErrorKind::kInternal,
                "EvaluateTriangulation: truth for " +
                    std::to_string(truth.points.size()) + " points / " +
                    std::to_string(truth.gross.size()) + " observations, batch has " +
                    std::to_string(num_points) + " / " +
                    std::to_string(batch.observations.size()));
  }
  // The oracle: linear start and the same refinement, on the true inlier set.
  std::vector<std::optional<Eigen::Vector3d>> oracle(num_points);
  ParallelFor(0, num_points, [&](std::size_t p) {
    if (!truth.points[p]) return;
    std::uint64_t good = 0;
    const std::span<const ViewObservation> observations = batch.Point(p);
    for (std::size_t i = 0; i < observations.size(); ++i) {
      if (!truth.gross[batch.begin[p] + i]) good |= std::uint64_t{1} << i;
    }
    Eigen::Vector3d x;
    if (PopCount(good) < 2 || !TriangulateLinear(views, observations, good, &x)) return;
    RefinePoint(views, observations, good, refinement, &x);
    oracle[p] = x;
  });

  TriangulationEvaluation evaluation;
  double sum = 0.0, oracle_sum = 0.0;
  long valid = 0, gross_rejected = 0, good_rejected = 0;
  for (std::size_t p = 0; p < num_points; ++p) {
    const RobustPoint& point = result.points[p];
    for (std::uint32_t k = batch.begin[p]; k < batch.begin[p + 1]; ++k) {
      const bool is_valid = point.ok() && (point.valid >> (k - batch.begin[p]) & 1);
      valid += is_valid;
      if (truth.gross[k]) {
        ++evaluation.num_gross;
        gross_rejected += !is_valid;
      } else {
        ++evaluation.num_good;
        good_rejected += !is_valid;
      }
    }
    if (!truth.points[p] || !oracle[p]) continue;
    if (!point.ok()) {
      ++evaluation.num_missing;
      continue;
    }
    ++evaluation.num_points;
    sum += (point.point_in_rig - *truth.points[p]).norm();
    oracle_sum += (*oracle[p] - *truth.points[p]).norm();
  }
  const auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
  evaluation.mpjpe_mm = 1e3 * ratio(sum, evaluation.num_points);
  evaluation.oracle_mpjpe_mm = 1e3 * ratio(oracle_sum, evaluation.num_points);
  evaluation.valid_fraction =
      ratio(static_cast<double>(valid), static_cast<double>(batch.observations.size()));
  evaluation.outlier_rejection = ratio(static_cast<double>(gross_rejected),
                                       static_cast<double>(evaluation.num_gross));
  evaluation.false_rejection =
      ratio(static_cast<double>(good_rejected), static_cast<double>(evaluation.num_good));
  return evaluation;
}

}  // namespace hoikit
