#include "option_checks.h"

#include <sstream>
#include <string>

namespace hoikit::cli {
namespace {

// 0.5, 1, 8192, 1e-06: the shortest form a person reads.
std::string Number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// A validator of numbers for which `ok` holds: "must be <what>" ("at least 1") in the
// error, `shown` ("≥1") after the type in the help.
CLI::Validator NumberCheck(const std::string& what, const std::string& shown,
                           std::function<bool(double)> ok) {
  return CLI::Validator(
      [what, ok](std::string& input) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(input, value)) return "not a number: " + input;
        if (!ok(value)) return "must be " + what + ", got " + input;
        return {};
      },
      shown);
}

}  // namespace

CLI::Validator AtLeast(double min) {
  return NumberCheck("at least " + Number(min), "≥" + Number(min),
                     [min](double x) { return x >= min; });
}

CLI::Validator Above(double min) {
  return NumberCheck("greater than " + Number(min), ">" + Number(min),
                     [min](double x) { return x > min; });
}

CLI::Validator Between(double min, double max) {
  return NumberCheck("from " + Number(min) + " to " + Number(max),
                     "[" + Number(min) + "," + Number(max) + "]",
                     [min, max](double x) { return x >= min && x <= max; });
}

}  // namespace hoikit::cli
