// hoikit simulate object-markers: an object mesh with markers on its surface seen in a
// tracked body's frame, and the true object_from_body
// (pipeline/simulate_object_markers_stage.h), the inputs of hoikit object register.
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/simulate_object_markers_stage.h"

namespace hoikit::cli {
namespace {

struct ObjectMarkersArgs {
  std::string out;
  SurfaceMarkersWorldOptions world;
  double noise_mm = 0.5;
  double radius_mm = 4.0;
};

int Run(ObjectMarkersArgs& args) {
  args.world.noise = args.noise_mm * 1e-3;
  args.world.marker_radius = args.radius_mm * 1e-3;
  const ObjectMarkersSummary s = WriteObjectMarkersWorld(args.out, args.world);
  std::printf("object-markers world: shape %s (%d faces), %d markers, %.3f mm noise, "
              "%.1f mm radius, seed %llu\nwrote %s, %s, %s\n",
              s.world.shape.c_str(), s.faces, s.world.markers, args.noise_mm,
              args.radius_mm, static_cast<unsigned long long>(s.world.seed),
              s.mesh.c_str(), s.markers.c_str(), s.truth.c_str());
  return 0;
}

}  // namespace

void AddSimulateObjectMarkers(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "object-markers",
      "An object mesh (object.ply) with markers on its surface in a tracked body's "
      "frame (markers.csv) and the true object_from_body (truth.yaml): the inputs of "
      "hoikit object register");
  auto args = std::make_shared<ObjectMarkersArgs>();
  sub->add_option("--out", args->out, "Output folder (created)")->required();
  sub->add_option("--shape", args->world.shape,
                  "blob (irregular 10 x 6 x 4 cm), tool (irregular 20 x 5 x 3.6 cm) or box "
                  "(rounded 8 x 5 x 3 cm, symmetric)")
      ->check(CLI::IsMember({"blob", "tool", "box"}))
      ->capture_default_str();
  sub->add_option("--markers", args->world.markers, "Number of markers (seed 003: 14)")
      ->check(AtLeast(1))
      ->capture_default_str();
  sub->add_option("--noise", args->noise_mm,
                  "Gaussian noise per axis on each marker, millimetres")
      ->check(AtLeast(0))
      ->capture_default_str();
  sub->add_option("--marker-radius", args->radius_mm, "Marker radius, millimetres")
      ->check(AtLeast(0))
      ->capture_default_str();
  sub->add_option("--seed", args->world.seed,
                  "Random seed (integer); the same seed gives identical files")
      ->capture_default_str();
  sub->callback([action, args] { *action = [args] { return Run(*args); }; });
}

}  // namespace hoikit::cli
