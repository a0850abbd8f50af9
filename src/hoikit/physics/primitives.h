// Closed-form mass properties of uniform solids, centred at `centre` (metres) with their
// axes along the frame's: a cuboid and a circular cylinder standing along z.
#pragma once

#include <Eigen/Core>

#include "hoikit/physics/mass_properties.h"

namespace hoikit {

// Inertia of a solid cuboid of mass m and size d about its centre, axes along its
// edges: m/12 diag(dy^2 + dz^2, dx^2 + dz^2, dx^2 + dy^2).
Eigen::Matrix3d CuboidInertia(double mass_kg, const Eigen::Vector3d& dims_m);

// A cuboid of the given mass (kg) or density (kg/m^3; mass = density * dx dy dz).
MassProperties CuboidOfMass(const Eigen::Vector3d& dims_m, double mass_kg,
                            const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
MassProperties CuboidOfDensity(const Eigen::Vector3d& dims_m, double density_kg_m3,
                               const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

// A cylinder of radius r and height h along z: m = density pi r^2 h,
// I = diag(m (3 r^2 + h^2) / 12, same, m r^2 / 2).
MassProperties CylinderOfDensity(double radius_m, double height_m, double density_kg_m3,
                                 const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

}  // namespace hoikit
