#include "hoikit/multiview/observation.h"

#include <Eigen/Cholesky>
#include <cmath>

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
  // Each view gives (x p3 - p1) X = 0 and (y p3 - p2) X = 0 for X = [x; 1]; with the
  // rows [a | b] this is a x = -b, solved through the 3x3 normal equations.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!(mask >> i & 1)) continue;
    const ViewObservation& o = observations[i];
    const Eigen::Matrix<double, 3, 4>& p = views.views[o.view].cam_from_rig;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Matrix<double, 1, 4> row = o.normalised[axis] * p.row(2) - p.row(axis);
      const Eigen::Vector3d a = row.head<3>().transpose();
      const double norm2 = a.squaredNorm();
      if (!(norm2 > 0.0)) return false;
      ata.noalias() += a * a.transpose() / norm2;
      atb.noalias() -= a * (row(3) / norm2);
    }
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success ||
      !(ldlt.vectorD().minCoeff() > 1e-12 * ata.trace())) {
    return false;
  }
  const Eigen::Vector3d x = ldlt.solve(atb);
  if (!x.allFinite()) return false;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!(mask >> i & 1)) continue;
    const View& v = views.views[observations[i].view];
    if (!(v.rotation.row(2).dot(x) + v.translation.z() > min_depth)) return false;
  }
  *point_in_rig = x;
  return true;
}

}  // namespace hoikit
