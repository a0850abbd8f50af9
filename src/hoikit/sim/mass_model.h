// The modular test object of seed 004 §4.2 as the simulator builds it: a 3D-printed
// shell (its weighed mass spread uniformly over the outer cuboid) with a grid of
// cavities, some holding iron bars. The object is a physics ModularObjectConfig and its
// mass properties come from physics/modular_object.h, the code `hoikit mass` runs on
// the configuration the session stores (object.yaml), so the two cannot disagree; the
// session's ground_truth/mass_properties.yaml is the answer that physics estimates
// (seed 004 §2.1) are measured against.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/physics/mass_properties.h"
#include "hoikit/physics/modular_object.h"

namespace hoikit {

struct ModularObjectOptions {
  Eigen::Vector3d dims{0.10, 0.05, 0.05};  // outer size x, y, z, metres
  double shell_mass_kg = 0.085;            // printed body and cover, PLA
  int cavities_x = 6, cavities_y = 6;      // 36 cavities, a regular grid in x-y
  // Bars standing along z in the cavities (metres), of a material of the density table
  // (physics/materials.h): "iron bars" are low-carbon steel, 7870 kg/m^3.
  Eigen::Vector3d bar_dims{0.005, 0.005, 0.04};
  std::string bar_material = "mild_steel";
  int num_bars = 6;  // cavities filled, chosen from the seed

  void Check() const;
  double BarDensity() const;  // kg/m^3, of bar_material
};

struct ModularObject {
  ModularObjectOptions options;
  std::vector<int> filled;     // cavity indices, ascending (index = iy * cavities_x + ix)
  ModularObjectConfig config;  // the object as hoikit mass reads it
  MassProperties mass;         // ComputeModularObjectMass(config).total

  // Centre of cavity `index` in the object frame (its origin is the geometric centre).
  Eigen::Vector3d CavityCentre(int index) const { return config.cavities.Centre(index); }
};

// Picks `num_bars` distinct cavities from (seed) and computes the mass properties.
// The cavities fill the inner 80 % of the footprint (the walls take the rest).
ModularObject MakeModularObject(const ModularObjectOptions& options, std::uint64_t seed);

}  // namespace hoikit
