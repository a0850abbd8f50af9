// Template part of fuzz_harness.h.
#pragma once

#include "hoikit/core/error.h"

namespace hoikit::fuzz {

template <typename F>
int Refusable(F&& read) {
  try {
    read();
  } catch (const Error&) {
    // A refused input: the reader's documented behaviour.
  }
  return 0;
}

}  // namespace hoikit::fuzz
