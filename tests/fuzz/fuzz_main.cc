// libFuzzer's entry point for one target; HOIKIT_FUZZ_FUNCTION names the harness
// function (tests/fuzz/CMakeLists.txt builds one executable per function).
#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hoikit::fuzz::HOIKIT_FUZZ_FUNCTION(data, size);
}
