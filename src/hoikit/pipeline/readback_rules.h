// Test helper: reads every file under a folder through the reader its path names, and
// fails the test for a file that no rule covers (the synthetic worlds must write only
// what hoikit itself can read) and for a rule that matched no file (the world stopped
// writing something the test expects).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <regex>
#include <string>
#include <vector>

namespace hoikit::testing {

// A camera name in a rule's pattern.
inline constexpr char kCameraNamePattern[] = "[A-Za-z0-9_-]+";

struct ReadbackRule {
  // Matched against the whole path relative to the folder, '/'-separated.
  std::string pattern;
  // Reads the file (and checks what it read); a thrown hoikit::Error fails the test.
  std::function<void(const std::filesystem::path&)> read;
};

// Returns the number of files read.
inline int ReadEveryFile(const std::filesystem::path& root,
                         const std::vector<ReadbackRule>& rules) {
  std::vector<std::regex> patterns;
  for (const ReadbackRule& rule : rules) patterns.emplace_back(rule.pattern);
  std::vector<int> matched(rules.size(), 0);
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.is_directory()) continue;
    const std::string relative =
        std::filesystem::relative(entry.path(), root).generic_string();
    EXPECT_TRUE(entry.is_regular_file()) << relative << " is not a regular file";
    std::size_t r = 0;
    while (r < rules.size() && !std::regex_match(relative, patterns[r])) ++r;
    if (r == rules.size()) {
      ADD_FAILURE() << relative << ": no hoikit reader covers this file";
      continue;
    }
    ++matched[r];
    ++files;
    try {
      rules[r].read(entry.path());
    } catch (const std::exception& e) {
      ADD_FAILURE() << relative << ": " << e.what();
    }
  }
  for (std::size_t r = 0; r < rules.size(); ++r) {
    EXPECT_GT(matched[r], 0) << "no file matches " << rules[r].pattern;
  }
  return files;
}

}  // namespace hoikit::testing
