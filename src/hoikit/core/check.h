// Option checks in the Ceres style: "Options::x = v. Violated constraint: x > 0".
//
// The error is an OptionError: its what() is that message, for C++ callers who know
// the struct; its parts (struct, field, value, constraint) let a caller that knows the
// option by another name say it as the user wrote it. The CLI names the flag
// ("--pad: must be at least 0 and finite, got -0.5", apps/hoikit/option_names.h); a
// reader of a configuration file would name its key, throwing
// Error(kBadInput, e.Requirement(), {file, line, key}).
#pragma once

#include <functional>
#include <sstream>
#include <string>
#include <string_view>

#include "hoikit/core/error.h"

namespace hoikit {

// Names an option-struct field for people, given the field as the check wrote it
// ("pad_m", "import.image_width"); an empty result keeps the field's own name.
using OptionNamer = std::function<std::string(std::string_view field)>;

class OptionError : public Error {
 public:
  // kUsage; what() is "Options::field = value. Violated constraint: constraint".
  OptionError(std::string options_name, std::string field, std::string value,
              std::string constraint);

  const std::string& options_name() const { return options_name_; }  // "ContactOptions"
  const std::string& field() const { return field_; }                // "pad_m"
  std::string qualified_field() const { return options_name_ + "::" + field_; }
  const std::string& value() const { return value_; }            // "-0.5"
  const std::string& constraint() const { return constraint_; }  // "pad_m >= 0.0"

  // The constraint in words with the value: "must be at least 0 and finite, got -0.5".
  // Other fields the constraint mentions are named by `name_of` (when it gives a
  // name), like the field itself in a term that does not start with it.
  std::string Requirement(const OptionNamer& name_of = {}) const;

 private:
  std::string options_name_, field_, value_, constraint_;
};

// The C++ condition of a check in words for people, about `field`: "pad_m >= 0.0 &&
// std::isfinite(pad_m)" -> "at least 0 and finite"; "x > 0 && x < 1" -> "greater than
// 0 and less than 1"; "max_t > min_t" about max_t -> "greater than <name_of(min_t)>".
// Terms it cannot read are kept as written, their fields named by `name_of`.
std::string ConstraintInWords(std::string_view constraint, std::string_view field,
                              const OptionNamer& name_of = {});

// Throws OptionError when `ok` is false, naming the struct, field, value and rule.
template <typename T>
void CheckOption(bool ok, const char* options_name, const char* field, const T& value,
                 const char* constraint) {
  if (ok) {
    return;
  }
  std::ostringstream out;
  out << value;
  throw OptionError(options_name, field, out.str(), constraint);
}

}  // namespace hoikit

// HOIKIT_CHECK_OPTION(Options, field, constraint-expression)
#define HOIKIT_CHECK_OPTION(options_type, field, expr) \
  ::hoikit::CheckOption((expr), #options_type, #field, (field), #expr)
