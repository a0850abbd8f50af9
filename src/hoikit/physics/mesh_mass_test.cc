#include "hoikit/physics/mesh_mass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hoikit/physics/primitives.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/meshes.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

constexpr double kRel = 1e-12;  // relative agreement with the closed forms

// |a - b| relative to |b| (Frobenius / Euclidean norms).
template <typename A, typename B>
double Relative(const A& a, const B& b) {
  return (a - b).norm() / b.norm();
}

// A regular N-gon prism of circumradius r and height h along z, centred at the origin,
// outward-facing (the usual triangulated cylinder).
TriangleMesh Prism(double r, double h, int n) {
  TriangleMesh m;
  m.vertices.resize(3, 2 * n + 2);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    m.vertices.col(k) = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -h / 2);
    m.vertices.col(n + k) = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), h / 2);
  }
  m.vertices.col(2 * n) = Eigen::Vector3d(0, 0, -h / 2);
  m.vertices.col(2 * n + 1) = Eigen::Vector3d(0, 0, h / 2);
  m.faces.resize(3, 4 * n);
  for (int k = 0; k < n; ++k) {
    const int j = (k + 1) % n;
    m.faces.col(4 * k) = Eigen::Vector3i(k, j, n + j);          // side
    m.faces.col(4 * k + 1) = Eigen::Vector3i(k, n + j, n + k);  // side
    m.faces.col(4 * k + 2) = Eigen::Vector3i(2 * n, j, k);      // bottom, facing -z
    m.faces.col(4 * k + 3) = Eigen::Vector3i(2 * n + 1, n + k, n + j);  // top
  }
  return m;
}

// The same prism in closed form: area A = n r^2 sin(t) / 2 with t = 2 pi / n, polar
// second moment of area J = n r^4 sin(t) (2 + cos t) / 12 (sum over the n triangles
// centre-v_k-v_k+1 of A_k r^2 (2 + cos t) / 6), Ixx = Iyy = rho h J / 2 + m h^2 / 12.
MassProperties PrismClosedForm(double r, double h, int n, double rho) {
  const double t = 2 * std::numbers::pi / n;
  const double area = n * r * r * std::sin(t) / 2;
  const double polar = n * std::pow(r, 4) * std::sin(t) * (2 + std::cos(t)) / 12;
  MassProperties p;
  p.mass_kg = rho * area * h;
  p.inertia_about_com(2, 2) = rho * h * polar;
  p.inertia_about_com(0, 0) = rho * h * polar / 2 + p.mass_kg * h * h / 12;
  p.inertia_about_com(1, 1) = p.inertia_about_com(0, 0);
  return p;
}

MeshMassOptions Density(double rho) {
  MeshMassOptions o;
  o.density_kg_m3 = rho;
  return o;
}

TEST(MeshMass, BoxMatchesClosedForm) {
  const Eigen::Vector3d lo(-0.03, 0.01, 0.2), hi(0.07, 0.06, 0.25);
  const MeshMass m = MeshMassProperties(testing::Box(lo, hi), Density(1240));
  const Eigen::Vector3d dims = hi - lo;
  const MassProperties truth = CuboidOfDensity(dims, 1240, (lo + hi) / 2);
  EXPECT_LT(std::abs(m.volume_m3 - dims.prod()) / dims.prod(), kRel);
  EXPECT_LT(std::abs(m.properties.mass_kg - truth.mass_kg) / truth.mass_kg, kRel);
  EXPECT_LT(Relative(m.properties.com_in_object, truth.com_in_object), kRel);
  EXPECT_LT(Relative(m.properties.inertia_about_com, truth.inertia_about_com), kRel);
  EXPECT_EQ(m.faces_flipped, 0);
}

// The triangulated cylinder equals the regular prism's closed form exactly, and the
// analytic cylinder within the discretisation: the prism's volume falls short by
// 1 - n sin(2 pi/n) / (2 pi) ~ (2 pi/n)^2 / 6, and the inertia a little more.
TEST(MeshMass, CylinderMeshWithinItsDiscretisation) {
  const double r = 0.02, h = 0.07, rho = 2700;
  const MassProperties cylinder = CylinderOfDensity(r, h, rho);
  double last_error = 1.0;
  for (const int n : {16, 64, 256}) {
    const MeshMass m = MeshMassProperties(Prism(r, h, n), Density(rho));
    const MassProperties prism = PrismClosedForm(r, h, n, rho);
    EXPECT_LT(std::abs(m.properties.mass_kg - prism.mass_kg) / prism.mass_kg, kRel);
    EXPECT_LT(m.properties.com_in_object.norm(), kRel * r);
    EXPECT_LT(Relative(m.properties.inertia_about_com, prism.inertia_about_com), kRel);

    const double t = 2 * std::numbers::pi / n;
    const double deficit = 1 - n * std::sin(t) / (2 * std::numbers::pi);
    const double mass_error = 1 - m.properties.mass_kg / cylinder.mass_kg;
    EXPECT_NEAR(mass_error, deficit, kRel);
    const double inertia_error =
        Relative(m.properties.inertia_about_com, cylinder.inertia_about_com);
    EXPECT_LT(inertia_error, 3 * deficit) << n;
    EXPECT_LT(inertia_error, last_error / 15) << n;  // O(1/n^2): x4 in n, /16 in error
    last_error = inertia_error;
  }
}

// Moving and rotating the mesh moves the centre of mass and rotates the tensor:
// I' = R I R^T about the new centre, to 1e-12, far from the origin too.
TEST(MeshMass, MovedAndRotatedMesh) {
  std::mt19937 rng(7);
  const Eigen::Vector3d dims(0.1, 0.05, 0.04);
  const TriangleMesh box = testing::Box(-dims / 2, dims / 2);
  const MassProperties truth = CuboidOfDensity(dims, 7870);
  for (int trial = 0; trial < 5; ++trial) {
    const Rigid3d box_from_object(testing::RandomRotation(rng),
                                  Eigen::Vector3d(0.3, -2.0, 5.0) * trial);
    TriangleMesh moved = box;
    for (int v = 0; v < moved.vertices.cols(); ++v) {
      moved.vertices.col(v) = box_from_object * Eigen::Vector3d(box.vertices.col(v));
    }
    const MeshMass m = MeshMassProperties(moved, Density(7870));
    const MassProperties expected = ExpressIn(box_from_object, truth);
    EXPECT_LT(std::abs(m.properties.mass_kg - truth.mass_kg) / truth.mass_kg, 1e-12);
    EXPECT_LT((m.properties.com_in_object - expected.com_in_object).norm(),
              1e-12 * (1 + expected.com_in_object.norm()));
    EXPECT_LT(Relative(m.properties.inertia_about_com, expected.inertia_about_com),
              1e-12);
    // The principal moments do not depend on the pose.
    EXPECT_LT(Relative(PrincipalAxes(m.properties.inertia_about_com).moments,
                       PrincipalAxes(truth.inertia_about_com).moments),
              1e-9);
  }
}

TriangleMesh CubeWithFlippedFace() {
  TriangleMesh cube =
      testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones() * 0.02);
  std::swap(cube.faces(1, 4), cube.faces(2, 4));
  return cube;
}

TEST(MeshMass, CubeWithOneFlippedFaceIsRefused) {
  const TriangleMesh cube = CubeWithFlippedFace();
  const MeshTopology t = CheckMeshTopology(cube);
  EXPECT_TRUE(t.Closed());
  EXPECT_EQ(t.inconsistent_edges, 3);  // the flipped triangle's three edges
  EXPECT_EQ(t.boundary_edges, 0);
  const std::string message =
      testing::ErrorMessage([&] { MeshMassProperties(cube, Density(1000)); });
  EXPECT_NE(message.find("3 inconsistently oriented"), std::string::npos) << message;
  EXPECT_NE(message.find("repair"), std::string::npos) << message;
}

TEST(MeshMass, CubeWithOneFlippedFaceIsRepairedWhenAsked) {
  MeshMassOptions options = Density(1000);
  options.repair_orientation = true;
  const MeshMass m = MeshMassProperties(CubeWithFlippedFace(), options);
  EXPECT_EQ(m.faces_flipped, 1);
  const MassProperties truth = CuboidOfDensity(Eigen::Vector3d::Ones() * 0.02, 1000,
                                               Eigen::Vector3d::Ones() * 0.01);
  EXPECT_LT(std::abs(m.properties.mass_kg - truth.mass_kg) / truth.mass_kg, kRel);
  EXPECT_LT(Relative(m.properties.inertia_about_com, truth.inertia_about_com), kRel);
}

TEST(MeshMass, InsideOutMeshIsRefusedOrTurned) {
  TriangleMesh cube = testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  cube.faces.row(1).swap(cube.faces.row(2));
  EXPECT_NE(testing::ErrorMessage([&] {
              MeshMassProperties(cube, Density(1));
            }).find("clockwise"),
            std::string::npos);
  MeshMassOptions options = Density(1);
  options.repair_orientation = true;
  const MeshMass m = MeshMassProperties(cube, options);
  EXPECT_EQ(m.faces_flipped, 12);
  EXPECT_NEAR(m.volume_m3, 1.0, kRel);
}

TEST(MeshMass, MeshWithAHoleIsRefusedEvenWithRepair) {
  TriangleMesh open = testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  open.faces.conservativeResize(3, 11);
  EXPECT_EQ(CheckMeshTopology(open).boundary_edges, 3);
  MeshMassOptions options = Density(1);
  options.repair_orientation = true;
  const std::string message =
      testing::ErrorMessage([&] { MeshMassProperties(open, options); });
  EXPECT_NE(message.find("not closed"), std::string::npos) << message;
  EXPECT_NE(message.find("3 boundary"), std::string::npos) << message;
}

// A hollow box: an outer surface and an inner one facing into the void. The repair
// keeps the inner surface inward (it lies inside the outer one) even when the mesh
// comes with both facing out.
TEST(MeshMass, HollowBoxKeepsItsVoid) {
  const Eigen::Vector3d outer(0.1, 0.08, 0.06), inner(0.06, 0.04, 0.02);
  const Eigen::Vector3d offset(0.005, -0.01, 0.0);
  TriangleMesh a = testing::Box(-outer / 2, outer / 2);
  const TriangleMesh b = testing::Box(offset - inner / 2, offset + inner / 2);
  TriangleMesh hollow;
  hollow.vertices.resize(3, 16);
  hollow.vertices << a.vertices, b.vertices;
  hollow.faces.resize(3, 24);
  hollow.faces << a.faces, (b.faces.array() + 8).matrix();
  const MassProperties truth =
      CombineParts({{CuboidOfDensity(outer, 1240), false},
                    {CuboidOfDensity(inner, 1240, offset), true}});
  MeshMassOptions options = Density(1240);
  options.repair_orientation = true;
  const MeshMass m = MeshMassProperties(hollow, options);  // both outward as given
  EXPECT_EQ(m.faces_flipped, 12);
  EXPECT_LT(std::abs(m.properties.mass_kg - truth.mass_kg) / truth.mass_kg, kRel);
  EXPECT_LT(Relative(m.properties.com_in_object, truth.com_in_object), kRel);
  EXPECT_LT(Relative(m.properties.inertia_about_com, truth.inertia_about_com), kRel);
  // As given, with the inner surface facing out, it is refused: that would be a second
  // solid inside the first.
  const std::string message =
      testing::ErrorMessage([&] { MeshMassProperties(hollow, Density(1240)); });
  EXPECT_NE(message.find("12 faces are wound clockwise"), std::string::npos) << message;
}

}  // namespace
}  // namespace hoikit
