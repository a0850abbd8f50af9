#include "hoikit/multiview/observation.h"

#include <array>
#include <cmath>

#include "hoikit/geometry/triangulation.h"

namespace hoikit {

bool MakeObservation(const ViewSet& views, int view, const Eigen::Vector2d& pixel,
                     double score, ViewObservation* observation) {
  if (!pixel.allFinite() || !std::isfinite(score)) return false;
  const std::optional<Eigen::Vector2d> normalised =
      views.views[view].camera.CamFromImg(pixel);
  if (!normalised) return false;
  observation->view = view;
  observation->pixel = pixel;
  observation->normalised = *normalised;
  observation->score = score;
  return true;
}

bool TriangulateLinear(const ViewSet& views,
                       std::span<const ViewObservation> observations, std::uint64_t mask,
                       Eigen::Vector3d* point_in_rig, double min_depth) {
  if (PopCount(mask) < 2) return false;
  std::array<Eigen::Matrix<double, 3, 4>, kMaxViewsPerPoint> cams_from_rig;
  std::array<Eigen::Vector2d, kMaxViewsPerPoint> points_normalised;
  std::size_t n = 0;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!(mask >> i & 1)) continue;
    cams_from_rig[n] = views.views[observations[i].view].cam_from_rig;
    points_normalised[n] = observations[i].normalised;
    ++n;
  }
  TriangulationOptions options;
  options.method = LinearTriangulationMethod::kNormalEquations;
  options.min_depth = min_depth;
  return TriangulateLinearPoint(std::span(cams_from_rig.data(), n),
                                std::span(points_normalised.data(), n), options,
                                point_in_rig) == TriangulationStatus::kSuccess;
}

}  // namespace hoikit
