#include "hoikit/io/physics/contact_forces_csv.h"

#include <gtest/gtest.h>

#include <limits>

#include "hoikit/io/physics/mass_properties_truth_yaml.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

TEST(ContactForcesCsv, RoundTripIsExact) {
  TempDir dir;
  std::vector<ContactForceRow> rows;
  for (int step = 0; step < 3; ++step) {
    for (const char* finger : {"thumb", "index"}) {
      rows.push_back({step, finger, Eigen::Vector3d(0.1, -0.2, 1.0 / 3.0),
                      Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.01, 0.02, 4.0 + step),
                      4.0 + step});
    }
  }
  WriteContactForcesCsv(dir / "contact_forces.csv", rows);
  const std::vector<ContactForceRow> read =
      ReadContactForcesCsv(dir / "contact_forces.csv");
  ASSERT_EQ(read.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(read[i].step, rows[i].step);
    EXPECT_EQ(read[i].finger, rows[i].finger);
    EXPECT_EQ(read[i].point_in_object, rows[i].point_in_object);
    EXPECT_EQ(read[i].normal_in_object, rows[i].normal_in_object);
    EXPECT_EQ(read[i].force_in_object, rows[i].force_in_object);
    EXPECT_EQ(read[i].normal_n, rows[i].normal_n);
  }
}

TEST(ContactForcesCsv, BadRowsNameFileLineAndField) {
  TempDir dir;
  const auto path = dir / "contact_forces.csv";
  const std::string p = path.string();
  const std::string header = "step,finger,px,py,pz,nx,ny,nz,fx,fy,fz,normal_n\n";
  WriteText(path, header + "0,thumb,0,0,0,0,0,1,0,0,4,4\n0,index,0,0,0,0,0,1,0,0,4,x\n");
  EXPECT_EQ(ErrorMessage([&] { ReadContactForcesCsv(path); }),
            p + ":3: normal_n: not a number: 'x'");
  WriteText(path, "step,finger,px,py,pz,nx,ny,nz\n0,thumb,0,0,0,0,0,1\n");
  EXPECT_EQ(ErrorMessage([&] { ReadContactForcesCsv(path); }),
            p + ":1: fx: missing column");
  std::vector<ContactForceRow> rows(1);
  rows[0].finger = "thumb";
  rows[0].normal_n = std::numeric_limits<double>::infinity();
  EXPECT_NE(ErrorMessage([&] { WriteContactForcesCsv(path, rows); }, ErrorKind::kInternal)
                .find("refusing to write contact force 0"),
            std::string::npos);
}

TEST(ModularObjectTruthYaml, RoundTripIsExact) {
  TempDir dir;
  ModularObjectTruth truth;
  truth.mass.mass_kg = 0.13;
  truth.mass.com_in_object = Eigen::Vector3d(1e-3, -2e-3, 1.0 / 3.0 * 1e-3);
  truth.mass.inertia_about_com = Eigen::Vector3d(3e-5, 2e-4, 2.5e-4).asDiagonal();
  truth.object_dims_m = Eigen::Vector3d(0.1, 0.05, 0.05);
  truth.shell_mass_kg = 0.085;
  truth.bar_mass_kg = 7870.0 * 0.005 * 0.005 * 0.04;
  truth.bar_dims_m = Eigen::Vector3d(0.005, 0.005, 0.04);
  truth.cavities_x = 6;
  truth.cavities_y = 6;
  truth.filled_cavities = {3, 8};
  truth.filled_cavity_centres_m = {Eigen::Vector3d(0.01, 0.02, 0),
                                   Eigen::Vector3d(-0.01, 0, 0)};
  truth.gravity_m_s2 = 9.80665;
  WriteModularObjectTruthYaml(dir / "mass_properties.yaml", truth);
  const ModularObjectTruth read =
      ReadModularObjectTruthYaml(dir / "mass_properties.yaml");
  EXPECT_EQ(read.mass.mass_kg, truth.mass.mass_kg);
  EXPECT_EQ(read.mass.com_in_object, truth.mass.com_in_object);
  EXPECT_EQ(read.mass.inertia_about_com, truth.mass.inertia_about_com);
  EXPECT_EQ(read.bar_mass_kg, truth.bar_mass_kg);
  EXPECT_EQ(read.filled_cavities, truth.filled_cavities);
  EXPECT_EQ(read.filled_cavity_centres_m, truth.filled_cavity_centres_m);
  EXPECT_EQ(read.gravity_m_s2, truth.gravity_m_s2);
  // The plain mass-properties reader reads the truth file too.
  EXPECT_EQ(ReadMassPropertiesYaml(dir / "mass_properties.yaml").mass_kg, 0.13);

  truth.filled_cavities = {3, 36};
  WriteModularObjectTruthYaml(dir / "bad.yaml", truth);
  EXPECT_NE(ErrorMessage([&] {
              ReadModularObjectTruthYaml(dir / "bad.yaml");
            }).find("cavity 36 is not in the grid"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
