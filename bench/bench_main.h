// The main() of hoikit's stand-alone benchmark programs (the *_ratio_bench ones, which
// are not Google Benchmark programs): runs `run` and turns a hoikit::Error into its
// message on stderr and its exit code, as the hoikit program does.
#pragma once

#include <cstdio>

#include "hoikit/core/error.h"

namespace hoikit {

inline int RunBenchmarkProgram(int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", FormatError(e).c_str());
    return e.exit_code();
  }
}

}  // namespace hoikit
