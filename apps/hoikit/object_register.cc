// hoikit object register: the pose of an object mesh in the frame of the rigid body its
// surface markers form (seed 003 C.1, Eq. 1-2; pipeline/object_register_stage.h), with
// or without an initial pose. Exit 3 when the pose is not determined.
#include <cstdio>
#include <memory>
#include <numbers>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/object_register_stage.h"
#include "hoikit/report/object_register_report.h"

namespace hoikit::cli {
namespace {

struct RegisterArgs {
  ObjectRegisterOptions options;
  double alpha = 0.01;
  double radius_mm = 4.0;
  bool json = false;
};

int Run(RegisterArgs& args) {
  args.options.registration.local.alpha = args.alpha;
  args.options.registration.local.marker_radius = args.radius_mm * 1e-3;
  const ObjectRegisterSummary summary = RegisterObjectFromFiles(args.options);
  PrintObjectRegisterReport(summary, args.json, stdout, stderr);
  return summary.registration.best.determined ? 0 : 3;
}

}  // namespace

void AddObjectRegister(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "register",
      "Pose object_from_body of an object mesh from the markers on its surface (their "
      "positions in the tracked body's frame): Eq. 2 of seed 003 C.1 solved with Ceres, "
      "from many starts when no initial pose is given; per-marker distances, the "
      "pose's 1 sigma and any ambiguity (a symmetric object) reported");
  auto args = std::make_shared<RegisterArgs>();
  ObjectRegisterOptions& o = args->options;
  sub->add_option("--markers", o.markers,
                  "Markers CSV: id,x,y,z (metres, the rigid body's frame)")
      ->required();
  sub->add_option("--mesh", o.mesh, "Object mesh PLY (closed, outward-facing triangles)")
      ->required();
  sub->add_option("--mesh-scale", o.mesh_scale,
                  "Factor from the PLY's units to metres (1e-3 for millimetres)")
      ->check(Above(0))
      ->capture_default_str();
  sub->add_option("--init", o.init,
                  "Initial pose YAML (transform object_from_body, step_000); default: "
                  "none, search from the principal axes");
  sub->add_option("--out", o.out, "Pose YAML to write (transform object_from_body)");
  sub->add_option("--alpha", args->alpha,
                  "Eq. 2's gate: markers further than this from the surface are not "
                  "used, metres")
      ->check(Above(0))
      ->capture_default_str();
  sub->add_option("--marker-radius", args->radius_mm,
                  "Marker radius: centres sit this far outside the surface, millimetres "
                  "(seed 003: 4)")
      ->check(AtLeast(0))
      ->capture_default_str();
  sub->add_option("--inside-weight", o.registration.local.inside_weight,
                  "Residual factor of a marker inside the surface: 2 is Eq. 1 (contact + "
                  "penetration), 1 plain least squares")
      ->check(AtLeast(1))
      ->capture_default_str();
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Run(*args); }; });
}

}  // namespace hoikit::cli
