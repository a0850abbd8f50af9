#include "hoikit/physics/mesh_mass.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

struct VolumeIntegrals {
  double volume = 0;                                 // ∫ dV
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // ∫ x dV
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // ∫ x x^T dV
};

VolumeIntegrals Integrate(const TriangleMesh& mesh, const Eigen::Vector3d& r0) {
  VolumeIntegrals sum;
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)) - r0;
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)) - r0;
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)) - r0;
    const double d = a.dot(b.cross(c));
    const Eigen::Vector3d s = a + b + c;
    sum.volume += d / 6.0;
    sum.first += (d / 24.0) * s;
    sum.second += (d / 120.0) * (a * a.transpose() + b * b.transpose() +
                                 c * c.transpose() + s * s.transpose());
  }
  return sum;
}

}  // namespace

void MeshMassOptions::Check() const {
  HOIKIT_CHECK_OPTION(MeshMassOptions, density_kg_m3,
                      density_kg_m3 > 0 && std::isfinite(density_kg_m3));
}

MeshMass MeshMassProperties(const TriangleMesh& input, const MeshMassOptions& options) {
  options.Check();
  MeshMass out;
  out.topology = CheckMeshTopology(input);
  if (!out.topology.Closed()) {
    ThrowBadInput("the mesh is not closed (" + out.topology.Describe() +
                  "); a mass needs the closed surface of a solid");
  }
  // The repair is also the check: an orientation it would change is refused unless
  // the caller asked for the repair.
  OrientedMesh oriented = RepairOrientation(input);
  if (oriented.faces_flipped > 0 && !options.repair_orientation) {
    const std::string what =
        !out.topology.ConsistentlyOriented()
            ? "the mesh is not consistently oriented (" + out.topology.Describe() + ")"
            : "the mesh is oriented inwards: " + std::to_string(oriented.faces_flipped) +
                  " faces are wound clockwise seen from outside the solid";
    ThrowBadInput(what, {}, "repair its orientation (mesh option repair_orientation)");
  }
  out.faces_flipped = oriented.faces_flipped;
  const TriangleMesh& mesh = oriented.mesh;
  const Eigen::Vector3d r0 = mesh.vertices.rowwise().mean();
  const VolumeIntegrals v = Integrate(mesh, r0);
  if (!(v.volume > 0)) {
    ThrowBadInput("the mesh encloses no volume (" + std::to_string(v.volume) + " m^3)");
  }
  const Eigen::Vector3d com_rel = v.first / v.volume;
  const Eigen::Matrix3d central = v.second - v.volume * com_rel * com_rel.transpose();
  out.volume_m3 = v.volume;
  out.properties.mass_kg = options.density_kg_m3 * v.volume;
  out.properties.com_in_object = r0 + com_rel;
  Eigen::Matrix3d inertia =
      options.density_kg_m3 * (central.trace() * Eigen::Matrix3d::Identity() - central);
  out.properties.inertia_about_com = 0.5 * (inertia + inertia.transpose());
  return out;
}

}  // namespace hoikit
