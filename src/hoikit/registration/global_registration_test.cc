#include "hoikit/registration/global_registration.h"

#include <gtest/gtest.h>

#include <numbers>

#include "hoikit/core/angles.h"
#include "hoikit/core/error.h"
#include "hoikit/sim/surface_markers_world.h"

namespace hoikit {
namespace {


SurfaceMarkersWorld World(const std::string& shape, int markers, double noise,
                          std::uint64_t seed) {
  SurfaceMarkersWorldOptions options;
  options.shape = shape;
  options.markers = markers;
  options.noise = noise;
  options.marker_radius = 0.004;
  options.seed = seed;
  return MakeSurfaceMarkersWorld(options);
}

GlobalRegistrationOptions WithRadius() {
  GlobalRegistrationOptions options;
  options.local.marker_radius = 0.004;
  return options;
}

double PositionError(const Rigid3d& fit, const Rigid3d& truth) {
  return (fit.Inverse().translation - truth.Inverse().translation).norm();
}

// Is `truth` the best pose or one of the alternatives?
double BestRotationError(const GlobalRegistration& g, const Rigid3d& truth) {
  double best = RotationDistance(g.best.object_from_body, truth);
  for (const auto& a : g.alternatives) {
    best = std::min(best, RotationDistance(a.object_from_body, truth));
  }
  return best;
}

// Without any initial pose, noiseless markers on the asymmetric shapes give the exact
// pose and no alternative.
TEST(GlobalRegistrationTest, FindsTheExactPoseWithoutAnInitialPose) {
  for (const auto& [shape, seed] : {std::pair<std::string, std::uint64_t>{"blob", 1},
                                   {"tool", 2}}) {
    const SurfaceMarkersWorld world = World(shape, 14, 0.0, seed);
    const GlobalRegistration g =
        RegisterObjectGlobally(MeshSurface(world.mesh), world.in_body, WithRadius());
    EXPECT_LT(RotationDistance(g.best.object_from_body, world.object_from_body), 1e-4)
        << shape << " seed " << seed;
    EXPECT_LT(PositionError(g.best.object_from_body, world.object_from_body), 1e-5);
    EXPECT_FALSE(g.ambiguous()) << shape << " seed " << seed;
    EXPECT_TRUE(g.best.determined) << g.best.undetermined_reason;
  }
}

// The rounded box's half-turns fit its markers as well as the truth: reported as
// alternatives, the truth among the four.
TEST(GlobalRegistrationTest, ReportsTheSymmetriesOfABox) {
  const SurfaceMarkersWorld world = World("box", 14, 0.0, 4);
  const GlobalRegistration g =
      RegisterObjectGlobally(MeshSurface(world.mesh), world.in_body, WithRadius());
  EXPECT_EQ(g.alternatives.size(), 3u);
  EXPECT_LT(BestRotationError(g, world.object_from_body), 1e-4);
}

// With 0.5 mm noise, worlds where the eight best coarse poses used to be copies of
// two or three wrong basins (tool: the half-turn about the long axis; box: the turns
// that swap its faces): the pose found, or one of the alternatives for the box, is the
// truth to within the noise (the rotation's Cramer-Rao bound here is 1-3 degrees).
TEST(GlobalRegistrationTest, FindsTheTrueBasinWithNoise) {
  for (const std::uint64_t seed : {107}) {
    const SurfaceMarkersWorld world = World("tool", 14, 0.0005, seed);
    const GlobalRegistration g =
        RegisterObjectGlobally(MeshSurface(world.mesh), world.in_body, WithRadius());
    EXPECT_LT(RotationDistance(g.best.object_from_body, world.object_from_body), 8 * kRadiansPerDegree)
        << "tool seed " << seed;
    EXPECT_LT(PositionError(g.best.object_from_body, world.object_from_body), 0.003);
  }
  for (const std::uint64_t seed : {105}) {
    const SurfaceMarkersWorld world = World("box", 14, 0.0005, seed);
    const GlobalRegistration g =
        RegisterObjectGlobally(MeshSurface(world.mesh), world.in_body, WithRadius());
    EXPECT_GE(g.alternatives.size(), 3u) << "box seed " << seed;
    EXPECT_LT(BestRotationError(g, world.object_from_body), 8 * kRadiansPerDegree) << "box seed " << seed;
  }
}

TEST(GlobalRegistrationTest, RejectsMarkersOffTheObject) {
  SurfaceMarkersWorld world = World("blob", 14, 0.0, 5);
  world.in_body *= 5.0;  // a five times larger marker set: no start fits
  EXPECT_THROW(RegisterObjectGlobally(MeshSurface(world.mesh), world.in_body, WithRadius()),
               Error);
}

}  // namespace
}  // namespace hoikit
