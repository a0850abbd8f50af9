#include "hoikit/io/base/json_lines.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hoikit/io/base/json_value.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

TEST(ForEachJsonLine, GivesEachObjectWithItsLineAndSkipsBlankLines) {
  const testing::TempDir dir;
  testing::WriteText(dir / "a.jsonl", "{\"k\": 1}\n\n{\"k\": 2}\n");
  std::vector<std::pair<int, int>> seen;  // (line, k)
  ForEachJsonLine(dir / "a.jsonl",
                  [&](const nlohmann::json& object, const ErrorLocation& at) {
                    seen.emplace_back(at.line, static_cast<int>(JsonInteger(object["k"], at)));
                  });
  EXPECT_EQ(seen, (std::vector<std::pair<int, int>>{{1, 1}, {3, 2}}));
}

TEST(ForEachJsonLine, ALineThatIsNotAnObjectNamesFileAndLine) {
  const testing::TempDir dir;
  testing::WriteText(dir / "b.jsonl", "{\"k\": 1}\n[1, 2]\n");
  const std::string message = testing::ErrorMessage(
      [&] {
        ForEachJsonLine(dir / "b.jsonl", [](const nlohmann::json&, const ErrorLocation&) {});
      },
      ErrorKind::kBadInput);
  EXPECT_NE(message.find("b.jsonl:2"), std::string::npos) << message;
  EXPECT_NE(message.find("expected a JSON object"), std::string::npos) << message;
}

TEST(ForEachJsonLine, AMissingFileIsNamedWithTheCallersWords) {
  const testing::TempDir dir;
  const std::string message = testing::ErrorMessage(
      [&] {
        ForEachJsonLine(dir / "none.jsonl", [](const nlohmann::json&, const ErrorLocation&) {},
                        "cannot read the true hand meshes");
      },
      ErrorKind::kBadInput);
  EXPECT_NE(message.find("cannot read the true hand meshes"), std::string::npos) << message;
}

}  // namespace
}  // namespace hoikit
