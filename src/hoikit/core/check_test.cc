#include "hoikit/core/check.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoikit {
namespace {

struct PadOptions {
  double pad_m = -0.5;
  void Check() const {
    HOIKIT_CHECK_OPTION(PadOptions, pad_m, pad_m >= 0.0 && std::isfinite(pad_m));
  }
};

TEST(OptionError, KeepsTheLibraryMessageAndItsParts) {
  try {
    PadOptions{}.Check();
    FAIL() << "expected an error";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_STREQ(e.what(),
                 "PadOptions::pad_m = -0.5. Violated constraint: pad_m >= 0.0 && "
                 "std::isfinite(pad_m)");
    EXPECT_EQ(e.qualified_field(), "PadOptions::pad_m");
    EXPECT_EQ(e.field(), "pad_m");
    EXPECT_EQ(e.value(), "-0.5");
    EXPECT_EQ(e.Requirement(), "must be at least 0 and finite, got -0.5");
  }
}

TEST(ConstraintInWords, ComparisonsBothWaysRound) {
  EXPECT_EQ(ConstraintInWords("x > 0.0", "x"), "greater than 0");
  EXPECT_EQ(ConstraintInWords("x >= 2 && x <= 64", "x"), "at least 2 and at most 64");
  EXPECT_EQ(ConstraintInWords("x > 0.0 && x < 1.0", "x"), "greater than 0 and less than 1");
  EXPECT_EQ(ConstraintInWords("0.5 < x", "x"), "greater than 0.5");
  EXPECT_EQ(ConstraintInWords("x != root", "x"), "other than root");
  EXPECT_EQ(ConstraintInWords("std::isfinite(x) && x > 1e-9", "x"),
            "finite and greater than 1e-9");
  EXPECT_EQ(ConstraintInWords("x < std::numbers::pi", "x"), "less than π");
  EXPECT_EQ(ConstraintInWords("x > -1000000000", "x"), "greater than -1000000000");
  EXPECT_EQ(ConstraintInWords("scene_id.value_or(0) >= 0", "scene_id.value_or(0)"),
            "at least 0");
}

TEST(ConstraintInWords, OtherFieldsByTheirNames) {
  const OptionNamer flags = [](std::string_view field) -> std::string {
    if (field == "min_threshold") return "--min";
    if (field == "max_score") return "--max-score";
    return {};  // keep the field's own name
  };
  EXPECT_EQ(ConstraintInWords("max_threshold > min_threshold", "max_threshold", flags),
            "greater than --min");
  EXPECT_EQ(ConstraintInWords("min_score >= 0 && min_score <= max_score && max_score <= 1",
                              "min_score", flags),
            "at least 0 and at most --max-score and --max-score at most 1");
  EXPECT_EQ(ConstraintInWords("n <= cols * rows", "n", flags), "at most cols * rows");
  EXPECT_EQ(ConstraintInWords("x < box_size_m / 4", "x"), "less than box_size_m / 4");
}

}  // namespace
}  // namespace hoikit
