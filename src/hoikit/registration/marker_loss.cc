#include "hoikit/registration/marker_loss.h"

#include <cmath>

namespace hoikit {

std::vector<MarkerFit> FitMarkers(const MeshSurface& surface,
                                  const Eigen::Matrix3Xd& markers_in_body,
                                  const Rigid3d& object_from_body, double alpha,
                                  double marker_radius) {
  std::vector<MarkerFit> fits(markers_in_body.cols());
  for (int k = 0; k < markers_in_body.cols(); ++k) {
    MarkerFit& fit = fits[k];
    fit.in_object = object_from_body * Eigen::Vector3d(markers_in_body.col(k));
    fit.signed_distance = surface.Closest(fit.in_object).signed_distance - marker_radius;
    fit.used = std::abs(fit.signed_distance) < alpha;
  }
  return fits;
}

double RegistrationObjective(const std::vector<MarkerFit>& fits) {
  double sum = 0.0;
  for (const MarkerFit& fit : fits) {
    if (fit.used) sum += MarkerLoss(fit.signed_distance);
  }
  return sum;
}

int CountUsed(const std::vector<MarkerFit>& fits) {
  int n = 0;
  for (const MarkerFit& fit : fits) n += fit.used;
  return n;
}

}  // namespace hoikit
