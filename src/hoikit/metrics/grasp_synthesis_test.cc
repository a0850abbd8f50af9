#include "hoikit/metrics/grasp_synthesis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hoikit/core/error.h"
#include "hoikit/testing/meshes.h"

namespace hoikit {
namespace {

using testing::Blob;
using testing::Box;

TriangleMesh Shifted(TriangleMesh mesh, const Eigen::Vector3d& by) {
  mesh.vertices.colwise() += by;
  return mesh;
}

TEST(GraspSynthesisTest, PenetrationVolumeOfTwoCubesIsExact) {
  // Hand [0.5, 10.5]^3 mm, tool shifted 5 mm in x: they share [5.5, 10.5] x
  // [0.5, 10.5]^2 mm = 500 mm^3, and exactly 5 x 10 x 10 lattice centres (faces at
  // half-millimetres, centres at whole ones).
  const TriangleMesh hand = Box(Eigen::Vector3d::Constant(0.0005), Eigen::Vector3d::Constant(0.0105));
  const TriangleMesh tool = Shifted(hand, {0.005, 0, 0});
  const GraspSample g = EvaluateGraspSample(hand, tool, {});
  EXPECT_NEAR(g.penetration_volume, 500e-9, 1e-18);
  EXPECT_TRUE(g.contact);
  EXPECT_FALSE(g.collision);  // no environment
}

TEST(GraspSynthesisTest, PenetrationVolumeOfTwoSpheresMatchesTheLens) {
  // Two spheres of radius R = 10 mm with centres d = 10 mm apart overlap in a lens of
  // volume pi (4R + d)(2R - d)^2 / 12 = 1309 mm^3. The meshes are fine UV spheres
  // (their volume is within 0.5 % of the sphere's) and the 1 mm voxels count ~1,290
  // centres, so agreement within 3 % covers both discretisations.
  const double r = 0.01, d = 0.01;
  const TriangleMesh hand = Blob(Eigen::Vector3d::Constant(r), 48, 72);
  const TriangleMesh tool = Shifted(hand, {d, 0.0003, 0.0007});  // off the lattice
  const double lens = std::numbers::pi * (4 * r + d) * std::pow(2 * r - d, 2) / 12.0;
  const GraspSample g = EvaluateGraspSample(hand, tool, {});
  EXPECT_NEAR(g.penetration_volume, lens, 0.03 * lens);
  EXPECT_GT(g.penetration_volume, 0.0);
}

TEST(GraspSynthesisTest, RatiosOnConstructedScenes) {
  // Tool: a 2 cm cube [0.5, 20.5]^3 mm (faces off the 1 mm lattice); environment: a cube at x = 5 cm (target object)
  // and one at y = 5 cm (left hand). Hands (1 cm cubes): a corner 2 mm from the tool's;
  // far from everything; overlapping the tool; overlapping the target object.
  const TriangleMesh tool = Box(Eigen::Vector3d::Constant(0.0005), Eigen::Vector3d::Constant(0.0205));
  const std::vector<TriangleMesh> environment = {Box({0.05, 0, 0}, {0.07, 0.02, 0.02}),
                                                 Box({0, 0.05, 0}, {0.02, 0.07, 0.02})};
  const TriangleMesh unit = Box({0, 0, 0}, {0.01, 0.01, 0.01});
  std::vector<GraspSample> samples;
  samples.push_back(EvaluateGraspSample(Shifted(unit, {0.0225, 0.0005, 0.0005}), tool, environment));
  samples.push_back(EvaluateGraspSample(Shifted(unit, {0.2, 0.2, 0.2}), tool, environment));
  samples.push_back(EvaluateGraspSample(Shifted(unit, {0.0155, 0.0055, 0.0055}), tool, environment));
  samples.push_back(EvaluateGraspSample(Shifted(unit, {0.0455, 0.0055, 0.0055}), tool, environment));
  EXPECT_TRUE(samples[0].contact);
  EXPECT_FALSE(samples[1].contact);
  EXPECT_TRUE(samples[2].contact);
  EXPECT_FALSE(samples[3].contact);
  EXPECT_TRUE(samples[3].collision);
  const GraspSynthesisSummary s = SummariseGrasps(samples);
  EXPECT_EQ(s.samples, 4);
  EXPECT_DOUBLE_EQ(s.contact_ratio, 0.5);  // samples 0 and 2
  EXPECT_DOUBLE_EQ(s.collision_ratio, 0.25);
  // Sample 2 shares [15.5, 20.5] x [5.5, 15.5]^2 mm with the tool: centres x in 16..20 (5),
  // y and z in 6..15 (10 each) = 500 mm^3; the mean over 4 samples is 125 mm^3.
  EXPECT_NEAR(samples[2].penetration_volume, 500e-9, 1e-18);
  EXPECT_NEAR(s.mean_penetration_volume, 125e-9, 1e-18);
}

TEST(GraspSynthesisTest, ContactAreaAndDepthOfCubes) {
  // A 1 cm cube hand (600 mm^2): inside a 3 cm tool cube all of it is in contact and
  // its deepest vertex is 10 mm from the tool's surface; beside a tool whose corners
  // are 2 mm from the hand's x = 10 mm face (contact is to the tool's vertices), the
  // vertices of that face carry half the area (the face's two triangles whole, one and
  // two thirds of the two triangles of each side face).
  const TriangleMesh hand = Box({0, 0, 0}, {0.01, 0.01, 0.01});
  const TriangleMesh big = Box(Eigen::Vector3d::Constant(-0.01), Eigen::Vector3d::Constant(0.02));
  const GraspSample inside = EvaluateGraspSample(hand, big, {});
  EXPECT_NEAR(inside.contact_area, 600e-6, 1e-15);
  EXPECT_NEAR(inside.penetration_depth, 0.01, 1e-12);
  const TriangleMesh beside = Box({0.012, 0, 0}, {0.03, 0.01, 0.01});
  const GraspSample touching = EvaluateGraspSample(hand, beside, {});
  EXPECT_NEAR(touching.contact_area, 300e-6, 1e-15);
  EXPECT_EQ(touching.penetration_depth, 0.0);
  EXPECT_EQ(EvaluateGraspSample(Shifted(hand, {0.1, 0, 0}), big, {}).contact_area, 0.0);
}

TEST(GraspSynthesisTest, AnOpenMeshIsAnError) {
  TriangleMesh open = Box({0, 0, 0}, {0.01, 0.01, 0.01});
  open.faces.conservativeResize(3, 11);
  const TriangleMesh closed = Box({0, 0, 0}, {0.01, 0.01, 0.01});
  try {
    EvaluateGraspSample(closed, closed, {open});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("environment 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EvaluateGraspSample(open, closed, {}), Error);
}

}  // namespace
}  // namespace hoikit
