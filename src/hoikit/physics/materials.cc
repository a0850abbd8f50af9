#include "hoikit/physics/materials.h"

#include <array>

namespace hoikit {
namespace {

constexpr std::array<Material, 12> kMaterials = {{
    {"abs", 1040.0,
     "ABS filament and moulding grades, 1.03-1.07 g/cm^3 (ISO 1183); 1.04 typical"},
    {"aluminium", 2700.0,
     "CRC Handbook of Chemistry and Physics, density of the elements: Al 2.70 g/cm^3 "
     "(alloy 6061: 2.70, ASM Handbook Vol. 2)"},
    {"brass", 8470.0,
     "CuZn39Pb3 (CW614N, free-cutting brass): 8.47 g/cm^3 (Deutsches Kupferinstitut "
     "material data sheet)"},
    {"copper", 8960.0, "CRC Handbook of Chemistry and Physics: Cu 8.96 g/cm^3"},
    {"iron", 7874.0, "CRC Handbook of Chemistry and Physics: pure Fe 7.874 g/cm^3"},
    {"lead", 11340.0, "CRC Handbook of Chemistry and Physics: Pb 11.34 g/cm^3"},
    {"mild_steel", 7870.0,
     "low-carbon steel AISI 1018/1020, the usual 'iron bar': 7.87 g/cm^3 (ASM Handbook "
     "Vol. 1)"},
    {"petg", 1270.0,
     "PETG filament (Eastman Eastar 6763 copolyester): specific gravity 1.27 "
     "(ASTM D792)"},
    {"pla", 1240.0,
     "PLA filament (NatureWorks Ingeo 4043D technical data sheet): specific gravity "
     "1.24 (ASTM D792); a print with infill weighs less"},
    {"stainless_steel", 8000.0, "AISI 304: 8.00 g/cm^3 (ASM Handbook Vol. 1)"},
    {"steel", 7850.0, "structural steel, EN 1993-1-1 (Eurocode 3) §3.2.6: 7850 kg/m^3"},
    {"tungsten", 19300.0, "CRC Handbook of Chemistry and Physics: W 19.3 g/cm^3"},
}};

}  // namespace

std::span<const Material> MaterialTable() { return kMaterials; }

std::optional<double> MaterialDensity(std::string_view name) {
  for (const Material& m : kMaterials) {
    if (m.name == name) return m.density_kg_m3;
  }
  return std::nullopt;
}

std::string MaterialNames() {
  std::string out;
  for (const Material& m : kMaterials) {
    if (!out.empty()) out += ", ";
    out += m.name;
  }
  return out;
}

}  // namespace hoikit
