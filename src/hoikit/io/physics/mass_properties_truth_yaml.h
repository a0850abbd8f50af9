// The true mass properties of a synthetic session's test object:
// ground_truth/mass_properties.yaml (docs/formats.md). The mass properties file
// (mass_properties_yaml.h: mass_kg, com_in_object, inertia_about_com; its reader reads
// this file too) followed by how the modular object of seed 004 §4.2 was built:
//
//   object_dims_m: !!opencv-matrix      3x1, outer size x, y, z, metres
//   shell_mass_kg: 8.5e-02              printed body and cover
//   bar_mass_kg: 7.87e-03               each iron bar
//   bar_dims_m: !!opencv-matrix         3x1, metres
//   cavity_grid: [ 6, 6 ]               cavities along x and y
//   filled_cavities: [ 3, 8, 14 ]       cavity index = iy * cavities_x + ix, ascending
//   filled_cavity_centres_m: !!opencv-matrix   one row per filled cavity, object
//                                       frame (absent when none is filled)
//   gravity_m_s2: 9.8066499999999994e+00   the gravity the contact forces balance
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "hoikit/io/physics/mass_properties_yaml.h"

namespace hoikit {

struct ModularObjectTruth {
  ObjectMassProperties mass;
  Eigen::Vector3d object_dims_m = Eigen::Vector3d::Zero();
  double shell_mass_kg = 0.0;
  double bar_mass_kg = 0.0;
  Eigen::Vector3d bar_dims_m = Eigen::Vector3d::Zero();
  int cavities_x = 0, cavities_y = 0;
  std::vector<int> filled_cavities;
  std::vector<Eigen::Vector3d> filled_cavity_centres_m;  // per filled cavity
  double gravity_m_s2 = 0.0;
};

// Writes atomically and exactly; a non-finite value is Error(kInternal).
void WriteModularObjectTruthYaml(const std::filesystem::path& path,
                                 const ModularObjectTruth& truth);
// Reads and validates (the mass properties as ReadMassPropertiesYaml; cavities inside
// the grid; one centre per filled cavity). Errors name the file and key.
ModularObjectTruth ReadModularObjectTruthYaml(const std::filesystem::path& path);

}  // namespace hoikit
