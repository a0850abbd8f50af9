#include "hoikit/multiview/smooth_evaluation.h"

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/core/median.h"

namespace hoikit {

SmoothEvaluation EvaluateSmoothTriangulation(const ViewSet& views, const HandBatch& hands,
                                             const SmoothTriangulation& smooth,
                                             const TriangulationTruth& truth,
                                             const PointRefinementOptions& refinement,
                                             bool palm_edges) {
  const std::size_t num_points = hands.batch.num_points();
  if (smooth.origin.size() != num_points || truth.points.size() != num_points) {
    throw Error(ErrorKind::kInternal,
                "EvaluateSmoothTriangulation: " + std::to_string(smooth.origin.size()) +
                    " results and " + std::to_string(truth.points.size()) +
                    " true points for a batch of " + std::to_string(num_points));
  }
  SmoothEvaluation out;
  BatchTriangulation measured = smooth.result;
  double filled_sum = 0.0;
  for (std::size_t p = 0; p < num_points; ++p) {
    if (smooth.origin[p] != SmoothOrigin::kFilled) continue;
    measured.points[p] = RobustPoint{};  // missing for the comparison
    if (!truth.points[p]) continue;
    ++out.filled_points;
    filled_sum += (smooth.result.points[p].point_in_rig - *truth.points[p]).norm();
  }
  out.refined = EvaluateTriangulation(views, hands.batch, measured, truth, refinement);
  out.filled_mpjpe_mm =
      out.filled_points > 0 ? 1e3 * filled_sum / out.filled_points : 0.0;

  const std::vector<std::array<int, 2>> edges = HandLengthEdges(palm_edges);
  double error_sum = 0.0;
  for (std::size_t i = 0; i < smooth.tracks.size(); ++i) {
    if (i >= smooth.edge_length_m.size()) break;
    const std::vector<double>& estimated = smooth.edge_length_m[i];
    for (std::size_t e = 0; e < edges.size() && e < estimated.size(); ++e) {
      if (estimated[e] <= 0.0) continue;
      std::vector<double> lengths;
      for (const HandTrackFrame& frame : smooth.tracks[i].frames) {
        const int a = frame.point[edges[e][0]], b = frame.point[edges[e][1]];
        if (a < 0 || b < 0 || !truth.points[a] || !truth.points[b]) continue;
        lengths.push_back((*truth.points[a] - *truth.points[b]).norm());
      }
      if (lengths.empty()) continue;
      ++out.edges;
      error_sum += std::abs(estimated[e] - Median(std::move(lengths)));
    }
  }
  out.edge_length_error_mm = out.edges > 0 ? 1e3 * error_sum / out.edges : 0.0;
  return out;
}

}  // namespace hoikit
