#include "hoikit/metrics/interaction.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/metrics/mesh_inside.h"
#include "hoikit/metrics/nearest_neighbor.h"

namespace hoikit {

Eigen::VectorXd InteractionField(const Eigen::Matrix3Xd& a_vertices,
                                 const Eigen::Matrix3Xd& b_vertices, double clamp) {
  const PointIndex index(b_vertices);
  Eigen::VectorXd field(a_vertices.cols());
  for (Eigen::Index i = 0; i < a_vertices.cols(); ++i) {
    field[i] = std::clamp(index.NearestDistance(a_vertices.col(i)), 0.0, clamp);
  }
  return field;
}

double FieldError(const Eigen::VectorXd& pred, const Eigen::VectorXd& gt) {
  assert(pred.size() == gt.size() && gt.size() > 0);
  return (pred - gt).cwiseAbs().mean();
}

void InteractionOptions::Check() const {
  HOIKIT_CHECK_OPTION(InteractionOptions, contact_distance, contact_distance > 0.0);
  HOIKIT_CHECK_OPTION(InteractionOptions, pitch, pitch > 0.0);
}

std::vector<Eigen::Vector3d> ObjectVoxelCentres(const TriangleMesh& object, double pitch,
                                                const Eigen::Vector3d& lo,
                                                const Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> centres;
  if (object.faces.cols() == 0) return centres;
  const InsideTester inside(object);
  const Eigen::Vector3d a = lo.cwiseMax(inside.min());
  const Eigen::Vector3d b = hi.cwiseMin(inside.max());
  if ((a.array() > b.array()).any()) return centres;
  const Eigen::Array3i k0 = (a.array() / pitch).ceil().cast<int>();
  const Eigen::Array3i k1 = (b.array() / pitch).floor().cast<int>();
  for (int i = k0.x(); i <= k1.x(); ++i) {
    for (int j = k0.y(); j <= k1.y(); ++j) {
      for (int k = k0.z(); k <= k1.z(); ++k) {
        const Eigen::Vector3d c(i * pitch, j * pitch, k * pitch);
        if (inside.Contains(c)) centres.push_back(c);
      }
    }
  }
  return centres;
}

InteractionResult EvaluateInteraction(const TriangleMesh& hand,
                                      const TriangleMesh& object,
                                      const InteractionOptions& options) {
  options.Check();
  if (hand.faces.cols() == 0) ThrowBadInput("the hand mesh has no faces");
  if (object.faces.cols() == 0) ThrowBadInput("the object mesh has no faces");
  InteractionResult r;
  const InsideTester in_object(object);
  const PointIndex object_index(object.vertices);
  for (Eigen::Index i = 0; i < hand.vertices.cols(); ++i) {
    const Eigen::Vector3d v = hand.vertices.col(i);
    const bool inside = in_object.Contains(v);
    const bool near =
        std::isfinite(object_index.NearestDistanceBelow(v, options.contact_distance));
    if (inside) {
      ++r.hand_vertices_inside;
      r.penetration_depth = std::max(r.penetration_depth, DistanceToSurface(object, v));
    }
    if (inside || near) ++r.hand_vertices_in_contact;
  }
  r.contact = r.hand_vertices_in_contact > 0;
  // Only voxels inside both bounding boxes can count.
  const InsideTester in_hand(hand);
  const std::vector<Eigen::Vector3d> voxels =
      ObjectVoxelCentres(object, options.pitch, in_hand.min(), in_hand.max());
  int count = 0;
  for (const Eigen::Vector3d& c : voxels) {
    if (in_hand.Contains(c)) ++count;
  }
  r.penetration_volume = count * options.pitch * options.pitch * options.pitch;
  r.collision = r.penetration_depth > 0.0 || r.penetration_volume > 0.0;
  return r;
}

InteractionSummary SummariseInteractions(const std::vector<InteractionResult>& results) {
  InteractionSummary s;
  s.samples = static_cast<int>(results.size());
  if (results.empty()) return s;
  for (const InteractionResult& r : results) {
    s.contact_ratio += r.contact ? 1.0 : 0.0;
    s.collision_ratio += r.collision ? 1.0 : 0.0;
    s.mean_penetration_volume += r.penetration_volume;
    s.mean_penetration_depth += r.penetration_depth;
  }
  s.contact_ratio /= s.samples;
  s.collision_ratio /= s.samples;
  s.mean_penetration_volume /= s.samples;
  s.mean_penetration_depth /= s.samples;
  return s;
}

}  // namespace hoikit
