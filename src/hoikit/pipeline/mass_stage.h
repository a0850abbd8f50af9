// The mass stage (`hoikit mass OBJECT.yaml | SESSION`): the modular object's mass,
// centre of mass, inertia about the centre of mass and principal moments from its
// configuration (io/physics/modular_object_yaml.h; a session's object.yaml), computed
// by physics/modular_object.h -- the code the box simulator's ground truth comes from,
// so on a simulated session the numbers equal ground_truth/mass_properties.yaml.
#pragma once

#include <filesystem>
#include <string>

#include "hoikit/physics/mass_properties.h"
#include "hoikit/physics/modular_object.h"

namespace hoikit {

struct MassStageOptions {
  // The shell's closed surface (PLY, metres, object frame) instead of the file's
  // `shell.mesh` or cuboid; empty: as the file says.
  std::filesystem::path mesh;
  // Repair the mesh's orientation instead of refusing an inconsistent one.
  bool repair_orientation = false;
  // Where to write the mass properties (io/physics/mass_properties_yaml.h); empty:
  // nothing is written.
  std::filesystem::path out;

  void Check() const;
};

struct MassStageSummary {
  std::filesystem::path config;  // the configuration read
  ModularObjectConfig object;
  ModularObjectMass mass;
  PrincipalInertia principal;  // of mass.total.inertia_about_com
  std::filesystem::path out;   // the file written, or empty
  double seconds = 0.0;

  // "Mass of OBJECT: 132.220 g, centre of mass (-1.587, -0.794, 0.000) mm, principal
  // moments 4.68e-05, 1.19e-04, 1.20e-04 kg m^2; 6 inserts in 36 cavities."
  std::string BriefReport() const;
};

// `input`: a configuration file, or a session folder (its object.yaml). Errors
// (kBadInput) name the file and key (io/physics/modular_object_yaml.h).
MassStageSummary ComputeObjectMass(const std::filesystem::path& input,
                                   const MassStageOptions& options = {});

}  // namespace hoikit
