// Densities of the materials the modular object's shell, cover and inserts are made of
// (seed 004 §4.2: a PLA print with bars "of different materials, such as iron"),
// kg/m^3 at room temperature, each with its source. A configuration may add or
// override entries (io/physics/modular_object_yaml.h, `materials:`).
//
// FDM prints are not solid: a part printed with infill weighs less than its volume
// times the filament's density, so a printed shell is best given by its weighed mass
// (the configuration's shell `mass_kg`), and "pla" is the filament's own density.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace hoikit {

struct Material {
  std::string_view name;  // lower case, the configuration's spelling
  double density_kg_m3;
  std::string_view source;
};

// The built-in table, sorted by name.
std::span<const Material> MaterialTable();

// The density of the named material of the table; nullopt when it is not listed.
std::optional<double> MaterialDensity(std::string_view name);

// "abs, aluminium, brass, ..." for error messages.
std::string MaterialNames();

}  // namespace hoikit
