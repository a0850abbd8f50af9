// hoikit physics SESSION: force-pose consistency per step and the mass and centre of
// mass from the fingertip forces alone, with what the rotation sequence can determine
// (seed 004 §2.1, §4.3; pipeline/physics_stage.h, docs/physics.md).
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/physics_stage.h"
#include "hoikit/report/physics_report.h"

namespace hoikit::cli {

int RunPhysics(int argc, char** argv) {
  CLI::App app(
      "Check the fingertip forces against the poses (equilibrium per step) and estimate "
      "the mass and centre of mass from the forces alone (docs/physics.md)",
      "hoikit physics");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session, object, along = "proportional", across = "free";
  bool json = false;
  PhysicsStageOptions options;
  app.add_option("session", session, "Session folder (after hoikit track, or --truth)")
      ->required();
  app.add_flag("--truth", options.use_truth,
               "Use the ground-truth poses and contact points of a synthetic session "
               "instead of results/ (default: results/ from hoikit track)");
  app.add_option("--object", object,
                 "Mass properties to check the equilibrium with: an object configuration "
                 "or a mass-properties YAML (default: SESSION/object.yaml, else "
                 "SESSION/ground_truth/mass_properties.yaml)");
  app.add_option("--thumb-shear-along", along,
                 "Contact model: the thumb's friction along the fingers' line: none, "
                 "proportional (an unknown fixed share of the weight, estimated) or free")
      ->check(CLI::IsMember({"none", "proportional", "free"}))
      ->capture_default_str();
  app.add_option("--thumb-shear-across", across,
                 "Contact model: the thumb's friction across the fingers' line (none, "
                 "proportional or free)")
      ->check(CLI::IsMember({"none", "proportional", "free"}))
      ->capture_default_str();
  app.add_option("--reading-sigma", options.estimate.reading_sigma_n,
                 "1-sigma noise of a force reading, newtons")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--contact-sigma", options.estimate.contact_sigma_m,
                 "1-sigma error of a tracked contact point, metres")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--normal-sigma", options.estimate.normal_sigma_rad,
                 "1-sigma tilt of a tracked contact normal, radians")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-com-sigma", options.estimate.max_com_sigma_m,
                 "A CoM component with a larger 1-sigma is reported as not identifiable, "
                 "metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--friction", options.equilibrium.friction_coefficient,
                 "Static friction coefficient of the fingertip pads; a step needing more "
                 "is flagged as slipped")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-residual-sigma", options.equilibrium.max_residual_sigma,
                 "A step whose force residual exceeds this many sigma is flagged as a "
                 "misread")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--gravity", options.gravity_m_s2,
                 "Gravitational acceleration along the box frame's -z, m/s^2")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--json", json, "Print the result as JSON (SI units)");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    options.object = object;
    options.estimate.thumb_shear_along = *ThumbShearFromName(along);
    options.estimate.thumb_shear_across = *ThumbShearFromName(across);
    options.equilibrium.reading_sigma_n = options.estimate.reading_sigma_n;
    const PhysicsStageSummary summary = CheckSessionPhysics(session, options);
    if (json) {
      std::printf("%s\n", PhysicsJson(summary).dump(2).c_str());
    } else {
      PrintPhysics(summary, stdout);
    }
    return 0;
  });
}

}  // namespace hoikit::cli
