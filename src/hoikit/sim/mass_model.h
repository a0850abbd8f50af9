// The modular test object of seed 004 §4.2 as a mass model: a 3D-printed shell
// (modelled as a uniform solid cuboid) with a grid of cavities, some holding iron
// bars. Mass, centre of mass and inertia follow exactly from the configuration, so
// the session's ground_truth/mass_properties.yaml is the answer that physics
// estimates (seed 004 §2.1) are measured against.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hoikit {

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d com_in_object = Eigen::Vector3d::Zero();  // metres, object frame
  // Inertia tensor about the centre of mass, axes of the object frame, kg m^2.
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();
};

struct ModularObjectOptions {
  Eigen::Vector3d dims{0.10, 0.05, 0.05};  // outer size x, y, z, metres
  double shell_mass_kg = 0.085;            // printed body and cover, PLA
  int cavities_x = 6, cavities_y = 6;      // 36 cavities, a regular grid in x-y
  // Iron bars standing along z in the cavities (metres, kg/m^3).
  Eigen::Vector3d bar_dims{0.005, 0.005, 0.04};
  double bar_density = 7870.0;
  int num_bars = 6;  // cavities filled, chosen from the seed

  void Check() const;
};

struct ModularObject {
  ModularObjectOptions options;
  std::vector<int> filled;  // cavity indices, ascending (index = iy * cavities_x + ix)
  MassProperties mass;

  // Centre of cavity `index` in the object frame (its origin is the geometric centre).
  Eigen::Vector3d CavityCentre(int index) const;
};

// Picks `num_bars` distinct cavities from (seed) and computes the mass properties.
ModularObject MakeModularObject(const ModularObjectOptions& options, std::uint64_t seed);

// Inertia of a solid cuboid of mass m and size d about its centre, axes along its
// edges: m/12 diag(dy^2 + dz^2, dx^2 + dz^2, dx^2 + dy^2).
Eigen::Matrix3d CuboidInertia(double mass, const Eigen::Vector3d& dims);

}  // namespace hoikit
