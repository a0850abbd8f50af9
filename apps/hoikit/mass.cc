// hoikit mass OBJECT.yaml | SESSION: the modular object's mass, centre of mass,
// inertia about the centre of mass and principal moments from its configuration
// (seed 004 §2.1, §4.2; pipeline/mass_stage.h, docs/physics.md).
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/mass_stage.h"
#include "hoikit/report/mass_report.h"

namespace hoikit::cli {

int RunMass(int argc, char** argv) {
  CLI::App app(
      "Mass, centre of mass, inertia about it and principal moments of the modular test "
      "object from its configuration (docs/physics.md)",
      "hoikit mass");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string input, mesh, out;
  bool json = false;
  MassStageOptions options;
  app.add_option(
         "object", input,
         "The object's configuration (YAML, docs/physics.md), or a session folder "
         "(its object.yaml)")
      ->required();
  app.add_option(
      "--mesh", mesh,
      "The shell's closed surface as PLY (metres, object frame) instead of the "
      "configuration's shell (default: as the configuration says)");
  app.add_flag(
      "--repair-orientation", options.repair_orientation,
      "Repair the mesh's face orientation instead of refusing a mesh whose faces "
      "are not consistently wound (default: refuse)");
  app.add_option("--out", out,
                 "Also write the mass properties to this YAML file (mass_kg, "
                 "com_in_object, inertia_about_com; default: none)");
  app.add_flag("--json", json, "Print the result as JSON (SI units)");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    options.mesh = mesh;
    options.out = out;
    const MassStageSummary summary = ComputeObjectMass(input, options);
    if (json) {
      std::printf("%s\n", MassJson(summary).dump(2).c_str());
    } else {
      PrintMass(summary, stdout);
    }
    return 0;
  });
}

}  // namespace hoikit::cli
