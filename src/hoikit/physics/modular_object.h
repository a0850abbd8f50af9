// The modular test object of seed 004 §4.2 as a composite body: a 3D-printed shell of
// fixed outer shape closed by a cover, with a regular grid of cavities, each of which
// may hold one removable insert (a bar of iron, brass, ...). Its mass, centre of mass
// and inertia follow from the configuration (io/physics/modular_object_yaml.h reads
// it from YAML; docs/physics.md documents it).
//
// Object frame: origin at the centre of the shell's bounding cuboid, axes along its
// edges, cavities in a grid in x-y (index = iy * nx + ix), inserts standing along z.
//
// The body is the signed sum, in this order, of
//   + the shell: the cuboid `dims_m` (or its closed mesh) of uniform density;
//   - one void per cavity (when `void_dims_m` is given), of the shell's density;
//   + each insert, a cuboid centred in its cavity (configuration order);
//   + the cover, when there is one.
// A shell given by its weighed mass spreads it uniformly over the solid that is left
// after the voids (density = mass / (V_shell - V_voids)); without voids the cavities
// are taken as part of that uniform solid. That last case is the simulator's object
// (sim/mass_model.h), so `hoikit simulate box` and `hoikit mass` share this code.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/physics/mass_properties.h"

namespace hoikit {

// What a solid weighs: a weighed mass spread uniformly over its volume, or the
// density of its material. Exactly one of mass_kg and density_kg_m3 is positive.
struct Filling {
  double mass_kg = 0.0;        // kg; 0 when given by density
  std::string material;        // the density's name (table or configuration), or empty
  double density_kg_m3 = 0.0;  // kg/m^3; 0 when weighed

  bool Weighed() const { return mass_kg > 0; }
};

struct ModularShell {
  Eigen::Vector3d dims_m{0.10, 0.05, 0.05};  // outer size x, y, z, metres
  Filling filling;
  // The shell's closed, outward-oriented surface in the object frame, in place of the
  // cuboid `dims_m` (which then only bounds the cavities and inserts).
  std::optional<TriangleMesh> mesh;
  bool repair_mesh_orientation = false;  // repair instead of refusing (mesh_mass.h)
};

struct ModularCover {
  Eigen::Vector3d dims_m = Eigen::Vector3d::Zero();    // a cuboid plate, metres
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // its centre, object frame
  Filling filling;
};

struct CavityGrid {
  int nx = 6, ny = 6;                                  // 36 cavities
  Eigen::Vector2d pitch_m = Eigen::Vector2d::Zero();   // centre-to-centre, x and y
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // centre of the grid
  // Size of each cavity's void, subtracted from the shell; zero: not subtracted.
  Eigen::Vector3d void_dims_m = Eigen::Vector3d::Zero();

  int Count() const { return nx * ny; }
  bool HasVoids() const { return void_dims_m.minCoeff() > 0; }
  // Centre of cavity `index` (0 .. Count()-1), object frame:
  // ((ix - (nx-1)/2) px, (iy - (ny-1)/2) py, 0) + centre_m.
  Eigen::Vector3d Centre(int index) const;
};

struct ModularInsert {
  int cavity = 0;
  Eigen::Vector3d dims_m = Eigen::Vector3d::Zero();  // cuboid, centred in the cavity
  Filling filling;
};

struct ModularObjectConfig {
  ModularShell shell;
  std::optional<ModularCover> cover;
  CavityGrid cavities;
  std::vector<ModularInsert> inserts;

  // Error(kBadInput) whose field names the configuration key ("inserts[2].cavity"):
  // a cavity outside the grid, two inserts in one cavity, a filling without exactly
  // one positive mass or density, a non-positive size or pitch, an insert larger than
  // its void, a cavity or insert reaching outside the shell's cuboid.
  void Check() const;
};

struct ModularObjectMass {
  MassProperties total;                // object frame
  double shell_mass_kg = 0.0;          // the shell after its voids
  double shell_density_kg_m3 = 0.0;    // of the material left
  double voids_volume_m3 = 0.0;        // all cavities (0 without voids)
  std::vector<double> insert_mass_kg;  // per insert, configuration order
  double cover_mass_kg = 0.0;
};

// Checks the configuration and sums the parts (above).
ModularObjectMass ComputeModularObjectMass(const ModularObjectConfig& config);

}  // namespace hoikit
