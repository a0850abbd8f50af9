#include "fuzz_harness.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace hoikit::fuzz {

namespace {

// This process's scratch folder, removed at exit.
struct ScratchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("hoikit_fuzz_" + std::to_string(::getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

}  // namespace

std::string ScratchFile(std::string_view content, const std::string& extension) {
  static const ScratchDir dir;
  const std::filesystem::path path = dir.path / ("input" + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(content.data(), static_cast<std::streamsize>(content.size()));
  return path.string();
}

}  // namespace hoikit::fuzz
