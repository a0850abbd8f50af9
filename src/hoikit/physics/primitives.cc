#include "hoikit/physics/primitives.h"

#include <numbers>

namespace hoikit {

Eigen::Matrix3d CuboidInertia(double mass_kg, const Eigen::Vector3d& d) {
  const double x2 = d.x() * d.x(), y2 = d.y() * d.y(), z2 = d.z() * d.z();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  inertia(0, 0) = mass_kg / 12.0 * (y2 + z2);
  inertia(1, 1) = mass_kg / 12.0 * (x2 + z2);
  inertia(2, 2) = mass_kg / 12.0 * (x2 + y2);
  return inertia;
}

MassProperties CuboidOfMass(const Eigen::Vector3d& dims_m, double mass_kg,
                            const Eigen::Vector3d& centre) {
  return {mass_kg, centre, CuboidInertia(mass_kg, dims_m)};
}

MassProperties CuboidOfDensity(const Eigen::Vector3d& dims_m, double density_kg_m3,
                               const Eigen::Vector3d& centre) {
  return CuboidOfMass(dims_m, density_kg_m3 * dims_m.prod(), centre);
}

MassProperties CylinderOfDensity(double radius_m, double height_m, double density_kg_m3,
                                 const Eigen::Vector3d& centre) {
  const double r2 = radius_m * radius_m;
  const double m = density_kg_m3 * std::numbers::pi * r2 * height_m;
  MassProperties out{m, centre, Eigen::Matrix3d::Zero()};
  out.inertia_about_com(0, 0) = m * (3 * r2 + height_m * height_m) / 12.0;
  out.inertia_about_com(1, 1) = out.inertia_about_com(0, 0);
  out.inertia_about_com(2, 2) = m * r2 / 2.0;
  return out;
}

}  // namespace hoikit
