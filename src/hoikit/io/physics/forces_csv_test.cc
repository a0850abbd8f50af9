#include "hoikit/io/physics/forces_csv.h"

#include <gtest/gtest.h>

#include <limits>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

TEST(ForcesCsv, RoundTripIsExact) {
  TempDir dir;
  std::vector<ForceReading> readings;
  for (int step = 0; step < 20; ++step) {
    for (const char* finger : {"thumb", "index", "middle", "pinky"}) {
      readings.push_back({step, finger, 4.0 / 3.0 + step * 0.01 + finger[0] * 1e-3});
    }
  }
  WriteForcesCsv(dir / "forces.csv", readings);
  const auto read = ReadForcesCsv(dir / "forces.csv");
  ASSERT_EQ(read.size(), readings.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].step, readings[i].step);
    EXPECT_EQ(read[i].finger, readings[i].finger);
    EXPECT_EQ(read[i].force_n, readings[i].force_n);
  }
}

TEST(ForcesCsv, BadRowsNameFileLineAndField) {
  TempDir dir;
  const auto path = dir / "forces.csv";
  const std::string p = path.string();
  WriteText(path, "step,finger,force_n\n0,thumb,1.5\n0,index,inf\n");
  EXPECT_EQ(ErrorMessage([&] { ReadForcesCsv(path); }),
            p + ":3: force_n: value is not finite: 'inf'");
  WriteText(path, "step,finger,force_n\n0,thumb,1.5\n# x\n0,thumb,1.6\n");
  EXPECT_EQ(ErrorMessage([&] { ReadForcesCsv(path); }),
            p + ":4: step: step 0 of thumb given twice (first on line 2)");
  WriteText(path, "step,force_n\n0,1.5\n");
  EXPECT_EQ(ErrorMessage([&] { ReadForcesCsv(path); }), p + ":1: finger: missing column");
  EXPECT_NE(ErrorMessage(
                [&] {
                  WriteForcesCsv(
                      path, {{0, "thumb", std::numeric_limits<double>::quiet_NaN()}});
                },
                ErrorKind::kInternal)
                .find("refusing to write reading 0"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
