// The mass properties of the test object: ground_truth/mass_properties.yaml of a
// synthetic session, and what the physics stage estimates (seed 004 §2.1):
//
//   %YAML:1.0
//   ---
//   mass_kg: 1.2e-01
//   com_in_object: !!opencv-matrix         # 3x1, metres, object frame
//   inertia_about_com: !!opencv-matrix     # 3x3, kg m^2, about the centre of mass,
//                                          # axes of the object frame
#pragma once

#include <Eigen/Core>
#include <filesystem>

#include "hoikit/physics/mass_properties.h"

namespace hoikit {

// The physics library's MassProperties (mass_kg, com_in_object, inertia_about_com).
using ObjectMassProperties = MassProperties;

// Writes atomically and exactly; non-finite values or mass <= 0 are Error(kInternal).
void WriteMassPropertiesYaml(const std::filesystem::path& path,
                             const ObjectMassProperties& properties);
// Reads and validates: mass > 0, inertia symmetric (to 1e-9 of its norm) with
// non-negative principal moments. Errors name the file and key.
ObjectMassProperties ReadMassPropertiesYaml(const std::filesystem::path& path);

}  // namespace hoikit
