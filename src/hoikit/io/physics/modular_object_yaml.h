// The modular test object's configuration (seed 004 §4.2): which shell, which cavity
// grid, which insert of which material in which cavity. `hoikit simulate box` writes
// it as SESSION/object.yaml; `hoikit mass` reads it (docs/physics.md). SI units; object
// frame: origin at the centre of the shell's bounding cuboid, axes along its edges.
//
//   %YAML:1.0
//   ---
//   shell:
//      dims_m: [ 0.1, 0.05, 0.05 ]      outer size x, y, z
//      mass_kg: 0.085                   weighed; or `material: pla` (a density)
//      mesh: shell.ply                  optional: its closed surface (object frame,
//                                       metres; relative to this file), replacing the
//                                       cuboid, which still bounds the cavities
//      repair_orientation: 0            optional, 1: repair the mesh's orientation
//   cavities:
//      grid: [ 6, 6 ]                   along x and y; index = iy * nx + ix
//      pitch_m: [ 0.01333, 0.00667 ]    centre-to-centre, x and y
//      centre_m: [ 0, 0, 0 ]            optional: centre of the grid (default origin)
//      void_dims_m: [ 0.006, 0.006, 0.042 ]   optional: each cavity's void, subtracted
//                                       from the shell (absent: the shell is uniform)
//   insert_dims_m: [ 0.005, 0.005, 0.04 ]     optional: size of every insert that
//                                       gives none
//   inserts:                            one per filled cavity, standing along z
//      - { cavity: 0, material: mild_steel }
//      - { cavity: 16, material: brass, dims_m: [ 0.005, 0.005, 0.03 ] }
//      - { cavity: 18, mass_kg: 0.0079 }          a weighed insert
//   cover:                              optional: a cuboid plate
//      dims_m: [ 0.1, 0.05, 0.003 ]
//      centre_m: [ 0, 0, 0.0265 ]
//      material: pla                    or mass_kg
//   materials:                          optional: densities (kg/m^3) added to or
//      resin_8k: 1150                   overriding the table of physics/materials.h
//
// A filling (shell, insert, cover) has either `mass_kg` or `material`. Unknown keys
// are refused (a misspelt key would otherwise be silently ignored).
#pragma once

#include <filesystem>

#include "hoikit/physics/modular_object.h"

namespace hoikit {

// Reads, resolves materials and meshes, and checks the configuration
// (ModularObjectConfig::Check). Errors (kBadInput) name the file and the key: a cavity
// that does not exist or already holds an insert, an unknown material, a density that
// is not positive, a missing or unknown key, a mesh that is not closed.
// `mesh_override`, when not empty, is the shell's mesh instead of `shell.mesh`;
// `repair_orientation` repairs the mesh's orientation whatever the file says.
ModularObjectConfig ReadModularObjectYaml(const std::filesystem::path& path,
                                          const std::filesystem::path& mesh_override = {},
                                          bool repair_orientation = false);

// True when `path` is a YAML file with a `shell` key (a configuration rather than,
// say, a mass-properties file). Error like ReadModularObjectYaml when it cannot be
// read or parsed.
bool IsModularObjectYaml(const std::filesystem::path& path);

// Writes atomically and exactly (every double round-trips). Materials are written by
// name; a density that differs from the table's (or a name it lacks) is written under
// `materials:`. A shell mesh is written as `mesh_file` (the caller writes the PLY);
// a config with a mesh and no `mesh_file` is Error(kInternal).
void WriteModularObjectYaml(const std::filesystem::path& path,
                            const ModularObjectConfig& config,
                            const std::filesystem::path& mesh_file = {});

}  // namespace hoikit
