#include "hoikit/io/physics/modular_object_yaml.h"

#include <gtest/gtest.h>

#include "hoikit/io/base/ply_writer.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

// The example of modular_object_yaml.h and docs/physics.md.
constexpr const char* kExample = R"(%YAML:1.0
---
shell:
   dims_m: [ 0.1, 0.05, 0.05 ]
   mass_kg: 0.085
cavities:
   grid: [ 6, 6 ]
   pitch_m: [ 0.013333333333333334, 0.0066666666666666671 ]
insert_dims_m: [ 0.005, 0.005, 0.04 ]
inserts:
   - { cavity: 0, material: mild_steel }
   - { cavity: 16, material: brass, dims_m: [ 0.005, 0.005, 0.03 ] }
   - { cavity: 18, mass_kg: 0.0079 }
   - { cavity: 20, material: resin_8k }
cover:
   dims_m: [ 0.1, 0.05, 0.003 ]
   centre_m: [ 0, 0, 0.0265 ]
   material: pla
materials:
   resin_8k: 1150
)";

// `text` with the first `from` replaced by `to`.
std::string Edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ModularObjectYaml, ReadsTheDocumentedExample) {
  TempDir dir;
  WriteText(dir / "object.yaml", kExample);
  const ModularObjectConfig c = ReadModularObjectYaml(dir / "object.yaml");
  EXPECT_EQ(c.shell.filling.mass_kg, 0.085);
  EXPECT_EQ(c.cavities.nx, 6);
  ASSERT_EQ(c.inserts.size(), 4u);
  EXPECT_EQ(c.inserts[0].filling.density_kg_m3, 7870.0);
  EXPECT_EQ(c.inserts[0].dims_m, Eigen::Vector3d(0.005, 0.005, 0.04));  // the default
  EXPECT_EQ(c.inserts[1].filling.density_kg_m3, 8470.0);
  EXPECT_EQ(c.inserts[1].dims_m.z(), 0.03);
  EXPECT_EQ(c.inserts[2].filling.mass_kg, 0.0079);
  EXPECT_EQ(c.inserts[3].filling.density_kg_m3, 1150.0);  // the file's own material
  ASSERT_TRUE(c.cover.has_value());
  EXPECT_EQ(c.cover->filling.density_kg_m3, 1240.0);
  EXPECT_GT(ComputeModularObjectMass(c).total.mass_kg, 0.085);
}

// Written and read back, every number is the same double, so the mass properties
// computed from the file equal those of the configuration bit for bit.
TEST(ModularObjectYaml, RoundTripIsExact) {
  TempDir dir;
  WriteText(dir / "a.yaml", kExample);
  ModularObjectConfig c = ReadModularObjectYaml(dir / "a.yaml");
  c.cavities.void_dims_m = Eigen::Vector3d(0.006, 0.006, 0.042);
  c.cavities.centre_m = Eigen::Vector3d(1.0 / 3e3, 0, -1e-4);
  c.inserts[0].filling.density_kg_m3 = 7000.0 + 1.0 / 3.0;  // not the table's: written
  c.inserts[0].filling.material = "odd_steel";
  WriteModularObjectYaml(dir / "b.yaml", c);
  const ModularObjectConfig r = ReadModularObjectYaml(dir / "b.yaml");
  const ModularObjectMass a = ComputeModularObjectMass(c),
                          b = ComputeModularObjectMass(r);
  EXPECT_EQ(a.total.mass_kg, b.total.mass_kg);
  EXPECT_EQ(a.total.com_in_object, b.total.com_in_object);
  EXPECT_EQ(a.total.inertia_about_com, b.total.inertia_about_com);
  EXPECT_EQ(r.cavities.pitch_m, c.cavities.pitch_m);
  EXPECT_EQ(r.inserts[0].filling.material, "odd_steel");
}

class ModularObjectYamlErrors : public ::testing::Test {
 protected:
  std::string ErrorOf(const std::string& text) {
    WriteText(dir_ / "object.yaml", text);
    return ErrorMessage([&] { ReadModularObjectYaml(dir_ / "object.yaml"); });
  }
  std::string File() const { return (dir_ / "object.yaml").string(); }
  TempDir dir_;
};

TEST_F(ModularObjectYamlErrors, CavityThatDoesNotExist) {
  EXPECT_EQ(ErrorOf(Edited(kExample, "cavity: 16", "cavity: 36")),
            File() +
                ": inserts[1].cavity: cavity 36 does not exist (the grid 6 x 6 has "
                "0-35)");
}

TEST_F(ModularObjectYamlErrors, TwoInsertsInOneCavity) {
  EXPECT_EQ(ErrorOf(Edited(kExample, "cavity: 18", "cavity: 0")),
            File() +
                ": inserts[2].cavity: cavity 0 already holds inserts[0]; a cavity "
                "takes one insert");
}

TEST_F(ModularObjectYamlErrors, UnknownMaterial) {
  const std::string message =
      ErrorOf(Edited(kExample, "material: brass", "material: unobtanium"));
  EXPECT_EQ(
      message.rfind(File() + ": inserts[1].material: unknown material 'unobtanium'", 0),
      0u)
      << message;
  EXPECT_NE(message.find("mild_steel"), std::string::npos) << message;  // the hint
}

TEST_F(ModularObjectYamlErrors, NegativeDensity) {
  EXPECT_EQ(ErrorOf(Edited(kExample, "resin_8k: 1150", "resin_8k: -1150")),
            File() + ": materials.resin_8k: density -1150.000000 kg/m^3 is not positive");
}

TEST_F(ModularObjectYamlErrors, MissingAndUnknownKeys) {
  EXPECT_EQ(ErrorOf(Edited(kExample, "mass_kg: 0.085", "mass_kgs: 0.085"))
                .rfind(File() + ": shell.mass_kgs: unknown key", 0),
            0u);
  EXPECT_EQ(ErrorOf(Edited(kExample, "   pitch_m:", "   pitches:"))
                .rfind(File() + ": cavities.pitches: unknown key", 0),
            0u);
  EXPECT_EQ(ErrorOf(Edited(kExample, "insert_dims_m:", "#")),
            File() +
                ": inserts[0].dims_m: missing key (hint: give dims_m here or "
                "insert_dims_m for all)");
  EXPECT_EQ(
      ErrorOf(Edited(kExample, "{ cavity: 18, mass_kg: 0.0079 }", "{ cavity: 18 }")),
      File() + ": inserts[2]: needs mass_kg (weighed, kg) or material (a density)");
}

// A shell mesh with one flipped triangle is refused under its key, and accepted with
// repair_orientation: 1, giving the cuboid shell's numbers.
TEST_F(ModularObjectYamlErrors, ShellMeshWithAFlippedFace) {
  const Eigen::Vector3d half(0.05, 0.025, 0.025);
  PlyMesh ply = CuboidPlyMesh(-half, half);
  std::swap(ply.faces[3][1], ply.faces[3][2]);
  WritePlyAscii(dir_ / "shell.ply", ply);
  const std::string with_mesh =
      Edited(kExample, "   mass_kg: 0.085\n", "   mass_kg: 0.085\n   mesh: shell.ply\n");
  const std::string message = ErrorOf(with_mesh);
  EXPECT_EQ(message.rfind(File() + ": shell.mesh: " + (dir_ / "shell.ply").string() +
                              ": the mesh is not consistently oriented",
                          0),
            0u)
      << message;
  WriteText(dir_ / "object.yaml", Edited(with_mesh, "mesh: shell.ply",
                                         "mesh: shell.ply\n   repair_orientation: 1"));
  const ModularObjectConfig repaired = ReadModularObjectYaml(dir_ / "object.yaml");
  WriteText(dir_ / "cuboid.yaml", kExample);
  const ModularObjectConfig cuboid = ReadModularObjectYaml(dir_ / "cuboid.yaml");
  const MassProperties a = ComputeModularObjectMass(repaired).total;
  const MassProperties b = ComputeModularObjectMass(cuboid).total;
  EXPECT_NEAR(a.mass_kg, b.mass_kg, 1e-15);
  EXPECT_LT((a.com_in_object - b.com_in_object).norm(), 1e-15);
  EXPECT_LT((a.inertia_about_com - b.inertia_about_com).norm(),
            1e-12 * b.inertia_about_com.norm());
}

}  // namespace
}  // namespace hoikit
