#include "hoikit/registration/registration_bound.h"

#include <gtest/gtest.h>

#include <numbers>

#include "hoikit/core/angles.h"
#include "hoikit/core/error.h"
#include "hoikit/registration/object_registration.h"
#include "hoikit/sim/surface_markers_world.h"
#include "hoikit/testing/meshes.h"

namespace hoikit {
namespace {


SurfaceMarkersWorld World(const std::string& shape, double noise, std::uint64_t seed) {
  SurfaceMarkersWorldOptions options;
  options.shape = shape;
  options.noise = noise;
  options.seed = seed;
  return MakeSurfaceMarkersWorld(options);
}

// The solver started at the truth is efficient: over many noisy worlds its RMS rotation
// and position errors are those of the bound (within the sampling error of 40 trials).
TEST(RegistrationBoundTest, TheSolverReachesTheBound) {
  ObjectRegistrationOptions options;
  options.marker_radius = 0.004;
  const int trials = 40;
  double rotation = 0.0, position = 0.0, bound_rotation = 0.0, bound_position = 0.0;
  for (int t = 0; t < trials; ++t) {
    const SurfaceMarkersWorld world = World("tool", 0.0005, 300 + t);
    const MeshSurface surface(world.mesh);
    const ObjectRegistration fit =
        RegisterObject(surface, world.in_body, world.object_from_body, options);
    rotation += std::pow(RotationDistance(fit.object_from_body, world.object_from_body), 2);
    position += (fit.object_from_body.Inverse().translation -
                 world.object_from_body.Inverse().translation)
                    .squaredNorm();
    const RegistrationBound bound = ComputeRegistrationBound(surface, world.in_object, 0.0005);
    ASSERT_TRUE(bound.determined);
    bound_rotation += std::pow(bound.rotation_rms, 2);
    bound_position += std::pow(bound.translation_rms, 2);
  }
  EXPECT_NEAR(std::sqrt(rotation / bound_rotation), 1.0, 0.3);
  EXPECT_NEAR(std::sqrt(position / bound_position), 1.0, 0.3);
}

// Seed 003's 14 markers at 0.5 mm on the three simulated shapes: the rotation bound is
// well above 0.3 degrees, so no estimator meets a 0.3 degree target there.
TEST(RegistrationBoundTest, FourteenMarkersAtHalfAMillimetre) {
  for (const std::string& shape : ObjectShapeNames()) {
    double sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const SurfaceMarkersWorld world = World(shape, 0.0005, seed);
      const RegistrationBound bound =
          ComputeRegistrationBound(MeshSurface(world.mesh), world.in_object, 0.0005);
      ASSERT_TRUE(bound.determined);
      sum += bound.rotation_rms;
    }
    EXPECT_GT(sum / 10, 0.8 * kRadiansPerDegree) << shape;
  }
}

// Markers at the vertices of a UV sphere cannot fix its turn about the poles (their
// normals lie in the meridian planes): the information matrix is singular.
TEST(RegistrationBoundTest, ASphereDoesNotFixTheRotation) {
  const TriangleMesh sphere = testing::Blob({0.05, 0.05, 0.05}, 12, 16);
  const Eigen::Matrix3Xd markers = sphere.vertices.leftCols(14);
  EXPECT_FALSE(ComputeRegistrationBound(MeshSurface(sphere), markers, 0.0005).determined);
  EXPECT_THROW(ComputeRegistrationBound(MeshSurface(sphere), markers, 0.0), Error);
}

}  // namespace
}  // namespace hoikit
