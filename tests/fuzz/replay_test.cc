// Replays every committed fuzz input (the seed corpora and the regression inputs of
// crashes found by `make fuzz`) through the harness in the normal build: each must be
// read or refused with a hoikit::Error, and nothing else may escape.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz_harness.h"

namespace hoikit::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> Inputs(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzReplay : public ::testing::TestWithParam<FuzzTarget> {};

TEST_P(FuzzReplay, EveryCommittedInputIsReadOrRefused) {
  const fs::path root = HOIKIT_FUZZ_DATA_DIR;
  int replayed = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    for (const fs::path& file : Inputs(root / kind / std::string(GetParam().name))) {
      std::ifstream in(file, std::ios::binary);
      const std::string bytes{std::istreambuf_iterator<char>(in), {}};
      EXPECT_NO_THROW(GetParam().function(
          reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()))
          << file;
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0) << "no inputs under " << root << " for " << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(FuzzTargets()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hoikit::fuzz
