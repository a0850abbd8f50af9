// hoikit's fuzz harness: one function per reader family that feeds arbitrary bytes to
// the readers and lets only hoikit::Error (a refused input) pass. Anything else (a
// crash, a sanitizer report, any other exception) is a bug. The functions are what the
// libFuzzer targets call (fuzz_main.cc, `make fuzz`) and what the normal build's
// replay test calls on the committed corpus and regression inputs (replay_test.cc).
//
// Input layout: the first byte selects the reader within the family (byte % number of
// readers), the remaining bytes are the file's content.
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace hoikit::fuzz {

using FuzzFunction = int (*)(const std::uint8_t* data, std::size_t size);

int FuzzCsv(const std::uint8_t* data, std::size_t size);         // CSV readers
int FuzzYaml(const std::uint8_t* data, std::size_t size);        // YAML readers
int FuzzKeypoints(const std::uint8_t* data, std::size_t size);   // keypoint JSON (lines)
int FuzzEval(const std::uint8_t* data, std::size_t size);        // evaluation files
int FuzzPly(const std::uint8_t* data, std::size_t size);         // PLY meshes
int FuzzRanging(const std::uint8_t* data, std::size_t size);     // ranging calibration
int FuzzDeviceLine(const std::uint8_t* data, std::size_t size);  // device protocol line

struct FuzzTarget {
  std::string_view name;  // folder under tests/data/fuzz/{corpus,regressions}
  FuzzFunction function;
};
const std::vector<FuzzTarget>& FuzzTargets();
inline void PrintTo(const FuzzTarget& target, std::ostream* os) { *os << target.name; }

// Writes `content` to this process's scratch file with extension `extension`
// (".csv", ...) and returns its path; the same path is reused by every call.
std::string ScratchFile(std::string_view content, const std::string& extension);

// Calls `read` and swallows hoikit::Error; returns 0 (libFuzzer's convention).
template <typename F>
int Refusable(F&& read);

}  // namespace hoikit::fuzz

#include "fuzz_harness_inl.h"
