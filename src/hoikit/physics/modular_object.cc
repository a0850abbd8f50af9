#include "hoikit/physics/modular_object.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/physics/mesh_mass.h"
#include "hoikit/physics/primitives.h"

namespace hoikit {
namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw Error(ErrorKind::kBadInput, what, {"", 0, field});
}

std::string Mm(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f) mm", 1e3 * v.x(), 1e3 * v.y(),
                1e3 * v.z());
  return buf;
}

void CheckFilling(const Filling& f, const std::string& field) {
  const bool mass = f.mass_kg > 0 && std::isfinite(f.mass_kg);
  const bool density = f.density_kg_m3 > 0 && std::isfinite(f.density_kg_m3);
  if (f.mass_kg < 0 || !std::isfinite(f.mass_kg)) {
    Fail(field + ".mass_kg", "mass " + std::to_string(f.mass_kg) + " kg is not positive");
  }
  if (f.density_kg_m3 < 0 || !std::isfinite(f.density_kg_m3)) {
    Fail(field + ".material",
         "density " + std::to_string(f.density_kg_m3) + " kg/m^3 is not positive");
  }
  if (mass == density) {
    Fail(field, mass ? "give mass_kg or material, not both"
                     : "needs mass_kg (weighed) or material (a density)");
  }
}

void CheckDims(const Eigen::Vector3d& d, const std::string& field) {
  if (!(d.minCoeff() > 0) || !d.allFinite()) {
    Fail(field, "size " + Mm(d) + " is not positive");
  }
}

// The box `dims` at `centre` within the cuboid `outer` centred at the origin.
bool Inside(const Eigen::Vector3d& centre, const Eigen::Vector3d& dims,
            const Eigen::Vector3d& outer) {
  const double tol = 1e-12;
  return ((centre.cwiseAbs() + dims / 2) - outer / 2).maxCoeff() <= tol;
}

MassProperties FilledCuboid(const Eigen::Vector3d& dims, const Filling& f,
                            const Eigen::Vector3d& centre) {
  return f.Weighed() ? CuboidOfMass(dims, f.mass_kg, centre)
                     : CuboidOfDensity(dims, f.density_kg_m3, centre);
}

}  // namespace

Eigen::Vector3d CavityGrid::Centre(int index) const {
  const int ix = index % nx, iy = index / nx;
  return Eigen::Vector3d((ix - (nx - 1) / 2.0) * pitch_m.x(),
                         (iy - (ny - 1) / 2.0) * pitch_m.y(), 0.0) +
         centre_m;
}

void ModularObjectConfig::Check() const {
  CheckDims(shell.dims_m, "shell.dims_m");
  CheckFilling(shell.filling, "shell");
  if (cavities.nx < 1 || cavities.ny < 1) {
    Fail("cavities.grid", "needs at least one cavity along x and y, not " +
                              std::to_string(cavities.nx) + " x " +
                              std::to_string(cavities.ny));
  }
  if (!(cavities.pitch_m.minCoeff() > 0) || !cavities.pitch_m.allFinite()) {
    Fail("cavities.pitch_m", "pitch is not positive");
  }
  if (cavities.void_dims_m.minCoeff() < 0 ||
      (cavities.void_dims_m.maxCoeff() > 0 && !cavities.HasVoids())) {
    Fail("cavities.void_dims_m",
         "void size " + Mm(cavities.void_dims_m) + " is not positive in every axis");
  }
  if (cavities.HasVoids()) {
    for (const int corner : {0, cavities.Count() - 1}) {
      if (!Inside(cavities.Centre(corner), cavities.void_dims_m, shell.dims_m)) {
        Fail("cavities", "cavity " + std::to_string(corner) + " at " +
                             Mm(cavities.Centre(corner)) + " reaches outside the shell " +
                             Mm(shell.dims_m));
      }
    }
  }
  std::map<int, std::size_t> holder;
  for (std::size_t i = 0; i < inserts.size(); ++i) {
    const ModularInsert& insert = inserts[i];
    const std::string field = "inserts[" + std::to_string(i) + "]";
    if (insert.cavity < 0 || insert.cavity >= cavities.Count()) {
      Fail(field + ".cavity",
           "cavity " + std::to_string(insert.cavity) + " does not exist (the grid " +
               std::to_string(cavities.nx) + " x " + std::to_string(cavities.ny) +
               " has 0-" + std::to_string(cavities.Count() - 1) + ")");
    }
    const auto [it, fresh] = holder.emplace(insert.cavity, i);
    if (!fresh) {
      Fail(field + ".cavity", "cavity " + std::to_string(insert.cavity) +
                                  " already holds inserts[" + std::to_string(it->second) +
                                  "]; a cavity takes one insert");
    }
    CheckDims(insert.dims_m, field + ".dims_m");
    CheckFilling(insert.filling, field);
    if (cavities.HasVoids() &&
        (insert.dims_m - cavities.void_dims_m).maxCoeff() > 1e-12) {
      Fail(field + ".dims_m", "insert " + Mm(insert.dims_m) + " does not fit the void " +
                                  Mm(cavities.void_dims_m));
    }
    if (!Inside(cavities.Centre(insert.cavity), insert.dims_m, shell.dims_m)) {
      Fail(field + ".dims_m", "insert " + Mm(insert.dims_m) + " in cavity " +
                                  std::to_string(insert.cavity) +
                                  " reaches outside the shell " + Mm(shell.dims_m));
    }
  }
  if (cover) {
    CheckDims(cover->dims_m, "cover.dims_m");
    CheckFilling(cover->filling, "cover");
  }
}

ModularObjectMass ComputeModularObjectMass(const ModularObjectConfig& config) {
  config.Check();
  ModularObjectMass out;
  const CavityGrid& grid = config.cavities;
  const Filling& fill = config.shell.filling;
  std::vector<SignedPart> parts;

  // The shell's solid (density 1 first when its density follows from its mass).
  MassProperties solid;
  double solid_volume = 0;
  if (config.shell.mesh) {
    MeshMassOptions mesh_options;
    mesh_options.density_kg_m3 = 1.0;
    mesh_options.repair_orientation = config.shell.repair_mesh_orientation;
    const MeshMass mesh = MeshMassProperties(*config.shell.mesh, mesh_options);
    solid = mesh.properties;
    solid_volume = mesh.volume_m3;
  } else {
    solid_volume = config.shell.dims_m.prod();
  }
  const double void_volume = grid.HasVoids() ? grid.void_dims_m.prod() : 0.0;
  out.voids_volume_m3 = void_volume * grid.Count();
  if (out.voids_volume_m3 >= solid_volume) {
    Fail("cavities.void_dims_m", "the voids take the whole shell");
  }
  const double density = fill.Weighed()
                             ? fill.mass_kg / (solid_volume - out.voids_volume_m3)
                             : fill.density_kg_m3;
  out.shell_density_kg_m3 = density;
  if (config.shell.mesh) {
    solid.mass_kg *= density;
    solid.inertia_about_com *= density;
    parts.push_back({solid, false});
  } else if (fill.Weighed() && !grid.HasVoids()) {
    parts.push_back({CuboidOfMass(config.shell.dims_m, fill.mass_kg), false});
  } else {
    parts.push_back({CuboidOfDensity(config.shell.dims_m, density), false});
  }
  out.shell_mass_kg = parts.front().properties.mass_kg;
  if (grid.HasVoids()) {
    for (int c = 0; c < grid.Count(); ++c) {
      parts.push_back({CuboidOfDensity(grid.void_dims_m, density, grid.Centre(c)), true});
      out.shell_mass_kg -= parts.back().properties.mass_kg;
    }
  }
  for (const ModularInsert& insert : config.inserts) {
    parts.push_back(
        {FilledCuboid(insert.dims_m, insert.filling, grid.Centre(insert.cavity)), false});
    out.insert_mass_kg.push_back(parts.back().properties.mass_kg);
  }
  if (config.cover) {
    parts.push_back({FilledCuboid(config.cover->dims_m, config.cover->filling,
                                  config.cover->centre_m),
                     false});
    out.cover_mass_kg = parts.back().properties.mass_kg;
  }
  out.total = CombineParts(parts);
  return out;
}

}  // namespace hoikit
