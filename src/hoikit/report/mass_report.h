// What `hoikit mass` prints: the object's mass, centre of mass, inertia about the
// centre of mass and principal moments, as text or JSON (SI units; the text shows g
// and mm too).
//
// JSON: {"config", "mass_kg", "com_in_object": [x, y, z], "inertia_about_com":
// [[3], [3], [3]] (rows), "principal_moments": [3] (ascending, kg m^2),
// "principal_axes": [[3], [3], [3]] (one unit axis per moment, object frame),
// "shell_mass_kg", "shell_density_kg_m3", "insert_mass_kg": [...], "cover_mass_kg",
// "cavities", "inserts", "out" (or null), "seconds"}. Numbers print with the shortest
// digits that read back to the same double, so they equal the YAML files' exactly.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/mass_stage.h"

namespace hoikit {

nlohmann::json MassJson(const MassStageSummary& summary);
void PrintMass(const MassStageSummary& summary, FILE* out);

}  // namespace hoikit
