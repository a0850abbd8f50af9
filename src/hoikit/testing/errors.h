// The message of the hoikit::Error a piece of code throws, for tests of error reports.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "hoikit/core/error.h"

namespace hoikit::testing {

// The one-line message of the Error `f` throws, checking its kind; fails the test when
// none is thrown.
template <typename F>
std::string ErrorMessage(F&& f, ErrorKind kind = ErrorKind::kBadInput) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(static_cast<int>(e.kind()), static_cast<int>(kind)) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected a hoikit::Error";
  return {};
}

}  // namespace hoikit::testing
