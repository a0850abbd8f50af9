// Range checks for numeric options whose messages speak as the user typed the option:
// "--max-hands: must be at least 1, got 0" (CLI11's own print the limits of a double
// with 309 digits). The help shows the range after the type, CLI11's default after
// "=": "INT:≥1=2", "FLOAT:[0,1]=0.5", "FLOAT:>0".
#pragma once

#include <CLI/CLI.hpp>

namespace hoikit::cli {

CLI::Validator AtLeast(double min);               // value ≥ min
CLI::Validator Above(double min);                 // value > min
CLI::Validator Between(double min, double max);   // min ≤ value ≤ max

}  // namespace hoikit::cli
