#include "hoikit/registration/object_registration.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "hoikit/core/angles.h"
#include "hoikit/core/error.h"
#include "hoikit/testing/meshes.h"
#include "hoikit/testing/surface_markers.h"

namespace hoikit {
namespace {


using testing::Blob;
using testing::MakeSurfaceMarkers;
using testing::PerturbPose;

// Errors of the object's pose in the body frame (where the object is).
double PositionError(const ObjectRegistration& fit, const Rigid3d& truth) {
  return (fit.object_from_body.Inverse().translation - truth.Inverse().translation).norm();
}

// 14 markers (seed 003 C.1's count) at 0.5 mm noise on two irregular blobs, initial
// pose 10 degrees and 5 mm off. 0.5 mm of noise along the normals of a smooth, roundish
// 5 cm object leaves the rotation uncertain by 1-2 degrees (the reported 1 sigma); the
// mean errors over 6 trials stay below 3 degrees and 1.5 mm, well inside the start.
TEST(ObjectRegistrationTest, RecoversThePoseOfFourteenNoisyMarkers) {
  const std::vector<TriangleMesh> meshes = {Blob({0.05, 0.03, 0.02}, 24, 32, 0.3),
                                            Blob({0.04, 0.04, 0.06}, 20, 28, 0.2)};
  std::mt19937 rng(3);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const MeshSurface surface(meshes[i]);
    double rotation = 0.0, position = 0.0;
    constexpr int kTrials = 6;
    for (int trial = 0; trial < kTrials; ++trial) {
      const auto world = MakeSurfaceMarkers(meshes[i], 14, 0.0005, rng);
      const Rigid3d init = PerturbPose(world.object_from_body, 10 * kRadiansPerDegree, 0.005, rng);
      const ObjectRegistration fit = RegisterObject(surface, world.in_body, init);
      rotation += RotationDistance(fit.object_from_body, world.object_from_body) / kTrials;
      position += PositionError(fit, world.object_from_body) / kTrials;
      EXPECT_EQ(fit.used_markers, 14);
      EXPECT_TRUE(fit.determined) << fit.undetermined_reason;
      EXPECT_GT(fit.rotation_sigma, 0.1 * kRadiansPerDegree);
      EXPECT_LT(fit.rotation_sigma, 5 * kRadiansPerDegree);
    }
    EXPECT_LT(rotation, 3 * kRadiansPerDegree) << "mesh " << i;
    EXPECT_LT(position, 0.0015) << "mesh " << i;
  }
}

TEST(ObjectRegistrationTest, AdamReachesTheSameMinimum) {
  const TriangleMesh mesh = Blob({0.05, 0.03, 0.02}, 24, 32, 0.3);
  const MeshSurface surface(mesh);
  std::mt19937 rng(5);
  const auto world = MakeSurfaceMarkers(mesh, 14, 0.0, rng);
  const Rigid3d init = PerturbPose(world.object_from_body, 5 * kRadiansPerDegree, 0.003, rng);
  const ObjectRegistration adam = RegisterObjectAdam(surface, world.in_body, init);
  EXPECT_LT(RotationDistance(adam.object_from_body, world.object_from_body), 0.1 * kRadiansPerDegree);
  EXPECT_LT(PositionError(adam, world.object_from_body), 0.0002);
}

TEST(ObjectRegistrationTest, NoiselessMarkersGiveTheExactPose) {
  const TriangleMesh mesh = Blob({0.05, 0.03, 0.02}, 24, 32, 0.3);
  const MeshSurface surface(mesh);
  std::mt19937 rng(11);
  const auto world = MakeSurfaceMarkers(mesh, 14, 0.0, rng);
  const ObjectRegistration fit = RegisterObject(
      surface, world.in_body, PerturbPose(world.object_from_body, 8 * kRadiansPerDegree, 0.004, rng));
  EXPECT_LT(RotationDistance(fit.object_from_body, world.object_from_body), 1e-6);
  EXPECT_LT(TranslationDistance(fit.object_from_body, world.object_from_body), 1e-8);
  EXPECT_LT(fit.objective, 1e-8);
  // A box's corners and edges: markers near them are the inside/outside test's hard
  // case (the pseudo-normals).
  const TriangleMesh box = testing::Box({-0.04, -0.025, -0.015}, {0.04, 0.025, 0.015});
  const auto on_box = MakeSurfaceMarkers(box, 14, 0.0, rng);
  const ObjectRegistration box_fit = RegisterObject(
      MeshSurface(box), on_box.in_body,
      PerturbPose(on_box.object_from_body, 3 * kRadiansPerDegree, 0.002, rng));
  EXPECT_LT(RotationDistance(box_fit.object_from_body, on_box.object_from_body), 1e-6);
  EXPECT_LT(PositionError(box_fit, on_box.object_from_body), 1e-8);
}

TEST(ObjectRegistrationTest, MarkersOnTwoFacesOrFourMarkersLeaveThePoseUndetermined) {
  // Markers on the top and one side of a box: it can slide along the edge between them.
  const TriangleMesh box = testing::Box({-0.04, -0.03, -0.02}, {0.04, 0.03, 0.02});
  Eigen::Matrix3Xd markers(3, 8);
  markers << 0.04, 0.04, 0.04, 0.04, -0.03, 0.0, 0.01, 0.03,  //
      -0.02, 0.01, 0.0, 0.02, -0.02, 0.01, -0.01, 0.02,        //
      -0.01, 0.01, 0.0, -0.015, 0.02, 0.02, 0.02, 0.02;
  const ObjectRegistration slide =
      RegisterObject(MeshSurface(box), markers, Rigid3d());
  EXPECT_FALSE(slide.determined);
  EXPECT_NE(slide.undetermined_reason.find("do not fix"), std::string::npos);
  // Four markers (the tracked set alone) cannot fix six degrees of freedom.
  std::mt19937 rng(13);
  const TriangleMesh blob = Blob({0.05, 0.03, 0.02}, 24, 32, 0.3);
  const auto four = MakeSurfaceMarkers(blob, 4, 0.0005, rng);
  const ObjectRegistration few = RegisterObject(MeshSurface(blob), four.in_body,
                                                four.object_from_body);
  EXPECT_FALSE(few.determined);
  EXPECT_NE(few.undetermined_reason.find("only 4 markers"), std::string::npos);
}

TEST(ObjectRegistrationTest, RejectsOpenMeshesAndMarkersFarFromTheSurface) {
  TriangleMesh open = Blob({0.05, 0.03, 0.02}, 12, 16, 0.3);
  std::mt19937 rng(17);
  const auto world = MakeSurfaceMarkers(open, 14, 0.0, rng);
  open.faces.conservativeResize(3, open.faces.cols() - 1);
  EXPECT_THROW(RegisterObject(MeshSurface(open), world.in_body, world.object_from_body),
               Error);
  const TriangleMesh blob = Blob({0.05, 0.03, 0.02}, 12, 16, 0.3);
  const Rigid3d far(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1, 0, 0));
  try {
    RegisterObject(MeshSurface(blob), world.in_body, far * world.object_from_body);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("within alpha"), std::string::npos) << e.what();
  }
  ObjectRegistrationOptions bad;
  bad.alpha = 0.0;
  EXPECT_THROW(bad.Check(), Error);
}

}  // namespace
}  // namespace hoikit
