#include "hoikit/io/physics/forces_csv.h"

#include <gtest/gtest.h>

#include <limits>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

ForceReadings SomeReadings() {
  ForceReadings readings;
  readings.fingers = {"thumb", "index", "middle", "pinky"};
  for (int step = 0; step < 20; ++step) {
    ForceStep s{step, step * 0.3141592653589793, {}};
    for (int f = 0; f < 4; ++f) s.force_n.push_back(4.0 / 3.0 + step * 0.01 + f * 1e-3);
    readings.steps.push_back(s);
  }
  return readings;
}

TEST(ForcesCsv, RoundTripIsExact) {
  TempDir dir;
  const ForceReadings readings = SomeReadings();
  WriteForcesCsv(dir / "forces.csv", readings);
  const ForceReadings read = ReadForcesCsv(dir / "forces.csv");
  EXPECT_EQ(read.fingers, readings.fingers);
  ASSERT_EQ(read.steps.size(), readings.steps.size());
  for (std::size_t i = 0; i < read.steps.size(); ++i) {
    EXPECT_EQ(read.steps[i].step, readings.steps[i].step);
    EXPECT_EQ(read.steps[i].rotation_rad, readings.steps[i].rotation_rad);
    EXPECT_EQ(read.steps[i].force_n, readings.steps[i].force_n);
  }
  EXPECT_EQ(read.Force(3, "middle"), readings.steps[3].force_n[2]);
}

TEST(ForcesCsv, WritesOneRowPerStepWithAColumnPerFinger) {
  TempDir dir;
  ForceReadings readings;
  readings.fingers = {"thumb", "index"};
  readings.steps = {{0, 0.0, {4.25, 1.5}}, {1, 0.5, {4.0, 1.75}}};
  WriteForcesCsv(dir / "forces.csv", readings);
  EXPECT_EQ(ReadText(dir / "forces.csv"),
            "step,rotation_rad,thumb_n,index_n\n"
            "# Fingertip force sensor readings per rotation step (FSR, newtons, range "
            "0-10 N).\n"
            "# rotation_rad: gripper rotation about its pronation axis (box y axis).\n"
            "0,0,4.25,1.5\n1,0.5,4,1.75\n");
}

TEST(ForcesCsv, BadFilesNameFileLineAndField) {
  TempDir dir;
  const auto path = dir / "forces.csv";
  const std::string p = path.string();
  WriteText(path, "step,rotation_rad,thumb_n\n0,0,1.5\n1,0.3,inf\n");
  EXPECT_EQ(ErrorMessage([&] { ReadForcesCsv(path); }),
            p + ":3: thumb_n: value is not finite: 'inf'");
  WriteText(path, "step,rotation_rad,thumb_n\n0,0,1.5\n# x\n0,0.3,1.6\n");
  EXPECT_EQ(ErrorMessage([&] { ReadForcesCsv(path); }),
            p + ":4: step: step 0 given twice (first on line 2)");
  WriteText(path, "step,thumb_n\n0,1.5\n");
  EXPECT_EQ(ErrorMessage([&] { ReadForcesCsv(path); }),
            p + ":1: rotation_rad: missing column");
  WriteText(path, "step,rotation_rad,finger,force_n\n0,0,thumb,1.5\n");
  EXPECT_NE(
      ErrorMessage([&] { ReadForcesCsv(path); }).find(":1: finger: unexpected column"),
      std::string::npos);
  WriteText(path, "step,rotation_rad\n0,0\n");
  EXPECT_NE(ErrorMessage([&] { ReadForcesCsv(path); }).find("no <finger>_n column"),
            std::string::npos);
  WriteText(path, "step,rotation_rad,thumb_n\n-1,0,1.5\n");
  EXPECT_EQ(ErrorMessage([&] { ReadForcesCsv(path); }),
            p + ":2: step: steps are non-negative");
}

TEST(ForcesCsv, RefusesToWriteWhatItCouldNotRead) {
  TempDir dir;
  const auto path = dir / "forces.csv";
  ForceReadings readings = SomeReadings();
  readings.steps[2].force_n[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorMessage([&] { WriteForcesCsv(path, readings); }, ErrorKind::kInternal)
                .find("refusing to write step 2"),
            std::string::npos);
  readings = SomeReadings();
  readings.steps[3].step = 2;
  EXPECT_NE(ErrorMessage([&] { WriteForcesCsv(path, readings); }, ErrorKind::kInternal)
                .find("repeated"),
            std::string::npos);
  readings = SomeReadings();
  readings.fingers[1] = "thumb";
  EXPECT_NE(ErrorMessage([&] { WriteForcesCsv(path, readings); }, ErrorKind::kInternal)
                .find("listed twice"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
