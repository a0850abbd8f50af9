#include "hoikit/physics/modular_object.h"

#include <gtest/gtest.h>

#include "hoikit/physics/materials.h"
#include "hoikit/physics/mesh_mass.h"
#include "hoikit/physics/primitives.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/meshes.h"

namespace hoikit {
namespace {

constexpr double kModuleSumRel = 1e-12;

ModularObjectConfig SeedObject() {
  ModularObjectConfig c;
  c.shell.dims_m = Eigen::Vector3d(0.10, 0.05, 0.05);
  c.shell.filling.mass_kg = 0.085;
  c.cavities.pitch_m = Eigen::Vector2d(0.8 * 0.10 / 6, 0.8 * 0.05 / 6);
  for (const int cavity : {0, 3, 16, 18, 26, 28}) {
    c.inserts.push_back({cavity,
                         Eigen::Vector3d(0.005, 0.005, 0.04),
                         {0.0, "mild_steel", *MaterialDensity("mild_steel")}});
  }
  return c;
}

// The same sums by another route: the tensor about the origin first, then moved to the
// centre of mass once.
MassProperties ByMomentsAboutOrigin(const std::vector<MassProperties>& parts) {
  MassProperties out;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d about_origin = Eigen::Matrix3d::Zero();
  for (const MassProperties& p : parts) {
    out.mass_kg += p.mass_kg;
    first += p.mass_kg * p.com_in_object;
    const Eigen::Vector3d& c = p.com_in_object;
    about_origin +=
        p.inertia_about_com +
        p.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  out.com_in_object = first / out.mass_kg;
  const Eigen::Vector3d& c = out.com_in_object;
  out.inertia_about_com =
      about_origin -
      out.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  return out;
}

TEST(ModularObject, WeighedShellWithBars) {
  const ModularObjectConfig config = SeedObject();
  const ModularObjectMass m = ComputeModularObjectMass(config);
  std::vector<MassProperties> parts = {CuboidOfMass(config.shell.dims_m, 0.085)};
  for (const ModularInsert& insert : config.inserts) {
    parts.push_back(
        CuboidOfDensity(insert.dims_m, 7870, config.cavities.Centre(insert.cavity)));
  }
  const MassProperties truth = ByMomentsAboutOrigin(parts);
  EXPECT_NEAR(m.total.mass_kg, 0.085 + 6 * 7870 * 0.005 * 0.005 * 0.04, 1e-15);
  EXPECT_LT((m.total.com_in_object - truth.com_in_object).norm(),
            kModuleSumRel * truth.com_in_object.norm());
  EXPECT_LT((m.total.inertia_about_com - truth.inertia_about_com).norm() /
                truth.inertia_about_com.norm(),
            kModuleSumRel);
  EXPECT_EQ(m.insert_mass_kg.size(), 6u);
  EXPECT_DOUBLE_EQ(m.shell_mass_kg, 0.085);
  // Cavity 0 is the corner at -x, -y.
  EXPECT_LT(
      (config.cavities.Centre(0) - Eigen::Vector3d(-2.5 * 0.08 / 6, -2.5 * 0.04 / 6, 0))
          .norm(),
      1e-17);
}

// Voids subtracted from a PLA shell agree with the mesh of the same solid: the outer
// surface and 36 inner box surfaces (oriented by the repair).
TEST(ModularObject, VoidsAgreeWithTheMeshOfTheHollowShell) {
  ModularObjectConfig config = SeedObject();
  config.inserts.resize(2);
  config.shell.filling = {0.0, "pla", 1240.0};
  config.cavities.void_dims_m = Eigen::Vector3d(0.006, 0.005, 0.042);
  config.cavities.centre_m = Eigen::Vector3d(0.001, 0.0, -0.002);
  const ModularObjectMass m = ComputeModularObjectMass(config);

  TriangleMesh shell = testing::Box(-config.shell.dims_m / 2, config.shell.dims_m / 2);
  for (int c = 0; c < config.cavities.Count(); ++c) {
    const Eigen::Vector3d centre = config.cavities.Centre(c);
    const TriangleMesh hole = testing::Box(centre - config.cavities.void_dims_m / 2,
                                           centre + config.cavities.void_dims_m / 2);
    const int nv = static_cast<int>(shell.vertices.cols());
    shell.vertices.conservativeResize(3, nv + 8);
    shell.vertices.rightCols(8) = hole.vertices;
    shell.faces.conservativeResize(3, shell.faces.cols() + 12);
    shell.faces.rightCols(12) = (hole.faces.array() + nv).matrix();
  }
  MeshMassOptions options;
  options.density_kg_m3 = 1240;
  options.repair_orientation = true;
  const MeshMass hollow = MeshMassProperties(shell, options);
  EXPECT_EQ(hollow.faces_flipped, 36 * 12);
  std::vector<SignedPart> parts = {{hollow.properties, false}};
  for (const ModularInsert& insert : config.inserts) {
    parts.push_back({CuboidOfDensity(insert.dims_m, insert.filling.density_kg_m3,
                                     config.cavities.Centre(insert.cavity)),
                     false});
  }
  const MassProperties truth = CombineParts(parts);
  EXPECT_LT(std::abs(m.total.mass_kg - truth.mass_kg) / truth.mass_kg, kModuleSumRel);
  EXPECT_LT((m.total.com_in_object - truth.com_in_object).norm(),
            kModuleSumRel * truth.com_in_object.norm());
  EXPECT_LT((m.total.inertia_about_com - truth.inertia_about_com).norm() /
                truth.inertia_about_com.norm(),
            1e-11);
  EXPECT_NEAR(m.shell_mass_kg, hollow.properties.mass_kg, 1e-15);
}

// A weighed shell with voids keeps its weighed mass: the density is that of the
// material left around the voids.
TEST(ModularObject, WeighedShellSpreadsItsMassAroundTheVoids) {
  ModularObjectConfig config = SeedObject();
  config.inserts.clear();
  config.cavities.void_dims_m = Eigen::Vector3d(0.006, 0.005, 0.042);
  const ModularObjectMass m = ComputeModularObjectMass(config);
  EXPECT_NEAR(m.total.mass_kg, 0.085, 1e-15);
  EXPECT_NEAR(m.shell_mass_kg, 0.085, 1e-15);
  EXPECT_NEAR(m.shell_density_kg_m3,
              0.085 / (config.shell.dims_m.prod() - 36 * 0.006 * 0.005 * 0.042), 1e-9);
  EXPECT_LT(m.total.com_in_object.norm(), 1e-15);  // the grid is centred
}

TEST(ModularObject, CoverAddsAPlate) {
  ModularObjectConfig config = SeedObject();
  config.cover = ModularCover{
      Eigen::Vector3d(0.1, 0.05, 0.003), Eigen::Vector3d(0, 0, 0.0265), {0.012, "", 0.0}};
  const ModularObjectMass with = ComputeModularObjectMass(config);
  const ModularObjectMass without = ComputeModularObjectMass(SeedObject());
  EXPECT_NEAR(with.total.mass_kg - without.total.mass_kg, 0.012, 1e-15);
  EXPECT_NEAR(with.total.com_in_object.z(), 0.012 * 0.0265 / with.total.mass_kg, 1e-15);
}

std::string CheckError(const ModularObjectConfig& config) {
  try {
    config.Check();
  } catch (const Error& e) {
    return e.where().field + ": " + e.message();
  }
  return "no error";
}

TEST(ModularObject, CheckNamesTheKey) {
  ModularObjectConfig c = SeedObject();
  c.inserts[2].cavity = 36;
  EXPECT_EQ(CheckError(c).rfind("inserts[2].cavity: cavity 36 does not exist", 0), 0u)
      << CheckError(c);
  c = SeedObject();
  c.inserts[4].cavity = c.inserts[1].cavity;
  EXPECT_EQ(
      CheckError(c).rfind("inserts[4].cavity: cavity 3 already holds inserts[1]", 0), 0u)
      << CheckError(c);
  c = SeedObject();
  c.inserts[0].filling.mass_kg = 0.01;
  EXPECT_EQ(CheckError(c).rfind("inserts[0]: give mass_kg or material, not both", 0), 0u);
  c = SeedObject();
  c.inserts[0].dims_m.z() = 0.06;
  EXPECT_NE(CheckError(c).find("reaches outside the shell"), std::string::npos);
  c = SeedObject();
  c.cavities.void_dims_m = Eigen::Vector3d(0.006, 0.005, 0.042);
  c.inserts[5].dims_m.x() = 0.007;
  EXPECT_EQ(CheckError(c).rfind("inserts[5].dims_m: insert", 0), 0u) << CheckError(c);
  c = SeedObject();
  c.shell.filling.mass_kg = 0;
  EXPECT_EQ(CheckError(c).rfind("shell: needs mass_kg", 0), 0u);
}

TEST(Materials, TableIsSortedWithSources) {
  const auto table = MaterialTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_GT(table[i].density_kg_m3, 0);
    EXPECT_FALSE(table[i].source.empty());
    if (i > 0) {
      EXPECT_LT(table[i - 1].name, table[i].name);
    }
  }
  EXPECT_EQ(MaterialDensity("pla"), 1240.0);
  EXPECT_FALSE(MaterialDensity("unobtanium"));
}

}  // namespace
}  // namespace hoikit
