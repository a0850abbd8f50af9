// Option checks in the Ceres style: "Options::x = v. Violated constraint: x > 0".
#pragma once

#include <sstream>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

// Throws Error(kUsage) when `ok` is false, naming the struct, field, value and rule.
template <typename T>
void CheckOption(bool ok, const char* options_name, const char* field, const T& value,
                 const char* constraint) {
  if (ok) {
    return;
  }
  std::ostringstream out;
  out << options_name << "::" << field << " = " << value
      << ". Violated constraint: " << constraint;
  ThrowUsage(out.str());
}

}  // namespace hoikit

// HOIKIT_CHECK_OPTION(Options, field, constraint-expression)
#define HOIKIT_CHECK_OPTION(options_type, field, expr) \
  ::hoikit::CheckOption((expr), #options_type, #field, (field), #expr)
