#include "hoikit/pipeline/mass_stage.h"

#include <fmt/format.h>

#include <chrono>

#include "hoikit/core/error.h"
#include "hoikit/io/physics/mass_properties_yaml.h"
#include "hoikit/io/physics/modular_object_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

void MassStageOptions::Check() const {}

std::string MassStageSummary::BriefReport() const {
  const MassProperties& m = mass.total;
  const Eigen::Vector3d c = 1e3 * m.com_in_object;
  return fmt::format(
      "Mass of {}: {:.3f} g, centre of mass ({:.3f}, {:.3f}, {:.3f}) mm, principal "
      "moments {:.3e}, {:.3e}, {:.3e} kg m^2; {} inserts in {} cavities.",
      config.string(), 1e3 * m.mass_kg, c.x(), c.y(), c.z(), principal.moments(0),
      principal.moments(1), principal.moments(2), object.inserts.size(),
      object.cavities.Count());
}

MassStageSummary ComputeObjectMass(const std::filesystem::path& input,
                                   const MassStageOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  MassStageSummary summary;
  summary.config =
      std::filesystem::is_directory(input) ? SessionLayout(input).ObjectConfig() : input;
  if (!std::filesystem::exists(summary.config)) {
    ThrowBadInput("no such configuration file", {summary.config.string()},
                  std::filesystem::is_directory(input)
                      ? "a session written before hoikit mass existed has none; give "
                        "the object's configuration (docs/physics.md)"
                      : "");
  }
  summary.object =
      ReadModularObjectYaml(summary.config, options.mesh, options.repair_orientation);
  try {
    summary.mass = ComputeModularObjectMass(summary.object);
  } catch (const Error& e) {
    throw Error(e.kind(), e.message(), {summary.config.string(), 0, e.where().field},
                e.hint());
  }
  summary.principal = PrincipalAxes(summary.mass.total.inertia_about_com);
  if (!options.out.empty()) {
    WriteMassPropertiesYaml(options.out, summary.mass.total);
    summary.out = options.out;
  }
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
