#include "hoikit/core/error.h"

#include <gtest/gtest.h>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

TEST(Error, FormatsFileLineFieldAndHint) {
  const Error error(ErrorKind::kBadInput, "not a number", {"markers/box.csv", 7, "x2"},
                    "use metres");
  EXPECT_STREQ(error.what(), "markers/box.csv:7: x2: not a number (hint: use metres)");
  EXPECT_EQ(error.exit_code(), 3);
  EXPECT_EQ(error.where().line, 7);
}

TEST(Error, OmitsEmptyParts) {
  const Error error(ErrorKind::kIo, "disk full");
  EXPECT_STREQ(error.what(), "disk full");
  EXPECT_EQ(error.exit_code(), 4);
}

struct ExampleOptions {
  double noise_px = -1.0;
  void Check() const { HOIKIT_CHECK_OPTION(ExampleOptions, noise_px, noise_px >= 0); }
};

TEST(CheckOption, NamesFieldValueAndConstraint) {
  try {
    ExampleOptions{}.Check();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_STREQ(e.what(),
                 "ExampleOptions::noise_px = -1. Violated constraint: noise_px >= 0");
  }
  EXPECT_NO_THROW(ExampleOptions{.noise_px = 0.5}.Check());
}

}  // namespace
}  // namespace hoikit
