#include "hoikit/io/base/yaml_key_line.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

// As cv::FileStorage writes a session.yaml: a header, nested maps indented by 3.
constexpr const char* kText =
    "%YAML:1.0\n"
    "---\n"
    "# a comment\n"
    "format: \"hoikit-session\"\n"
    "files:\n"
    "   fingertips: \"markers/fingertips.csv\"\n"
    "   capture:\n"
    "      num_steps: 9\n"
    "capture:\n"
    "\n"
    "   num_steps: 2\n"
    "   step_rotation_rad: 0.1\n"
    "fingertips: [ thumb tip, index ]\n";

TEST(YamlKeyLine, FindsTopLevelAndNestedKeys) {
  EXPECT_EQ(YamlKeyLine(kText, "format"), 4);
  EXPECT_EQ(YamlKeyLine(kText, "fingertips"), 13);  // not files.fingertips (line 6)
  EXPECT_EQ(YamlKeyLine(kText, "files.fingertips"), 6);
  EXPECT_EQ(YamlKeyLine(kText, "capture.num_steps"), 11);  // not files.capture's
  EXPECT_EQ(YamlKeyLine(kText, "capture.step_rotation_rad"), 12);
  EXPECT_EQ(YamlKeyLine(kText, "files.capture.num_steps"), 8);
}

TEST(YamlKeyLine, ZeroWhenMissing) {
  EXPECT_EQ(YamlKeyLine(kText, "form"), 0);  // a prefix of a key is not the key
  EXPECT_EQ(YamlKeyLine(kText, "files.num_steps"), 0);  // only deeper
  EXPECT_EQ(YamlKeyLine(kText, "format.x"), 0);
  EXPECT_EQ(YamlKeyLine(kText, ""), 0);
  EXPECT_EQ(YamlKeyLineInFile("/nonexistent/session.yaml", "format"), 0);
}

}  // namespace
}  // namespace hoikit
