#include "hoikit/io/physics/mass_properties_yaml.h"

#include <gtest/gtest.h>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

ObjectMassProperties Some() {
  ObjectMassProperties p;
  p.mass_kg = 0.1 + 1.0 / 3.0;
  p.com_in_object = {0.001 / 7.0, -0.002, 0.0003};
  p.inertia_about_com << 1e-4 / 3.0, 1e-7, 0.0, 1e-7, 2e-4, -3e-8, 0.0, -3e-8, 2.5e-4;
  return p;
}

TEST(MassPropertiesYaml, RoundTripIsExact) {
  TempDir dir;
  WriteMassPropertiesYaml(dir / "m.yaml", Some());
  const ObjectMassProperties read = ReadMassPropertiesYaml(dir / "m.yaml");
  EXPECT_EQ(read.mass_kg, Some().mass_kg);
  EXPECT_EQ(read.com_in_object, Some().com_in_object);
  EXPECT_EQ(read.inertia_about_com, Some().inertia_about_com);
}

TEST(MassPropertiesYaml, RefusesUnphysicalValues) {
  TempDir dir;
  const auto path = dir / "m.yaml";
  WriteMassPropertiesYaml(path, Some());
  std::string text = ReadText(path);
  text.replace(text.find("mass_kg: "), 9, "mass_kg: -");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadMassPropertiesYaml(path); }),
            path.string() + ": mass_kg: the mass must be positive");
  ObjectMassProperties bad = Some();
  bad.inertia_about_com(0, 1) = 1e-5;
  WriteMassPropertiesYaml(path, bad);
  EXPECT_EQ(ErrorMessage([&] { ReadMassPropertiesYaml(path); }),
            path.string() + ": inertia_about_com: the inertia tensor must be symmetric");
  bad = Some();
  bad.mass_kg = 0.0;
  EXPECT_EQ(
      ErrorMessage([&] { WriteMassPropertiesYaml(path, bad); }, ErrorKind::kInternal),
      path.string() + ": mass_kg: refusing to write a mass that is not positive");
}

}  // namespace
}  // namespace hoikit
