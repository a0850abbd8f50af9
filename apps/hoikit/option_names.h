// Which flag sets an option-struct field, so that an error a library check raises
// about the field (core/check.h) says the option as the user typed it: "--pad: must be
// at least 0 and finite, got -0.5" rather than "ContactOptions::pad_m = -0.5. Violated
// constraint: pad_m >= 0.0 && std::isfinite(pad_m)". RunGuarded (common.h) does it for
// every command.
//
// A flag named like the field is found by itself: the field's words joined by '-'
// ("max_hands": --max-hands), without a unit or "fraction" suffix ("pad_m": --pad,
// "gross_fraction": --gross) or a "num_" prefix ("num_frames": --frames). A flag named
// otherwise states the field it sets with SetsField.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>

namespace hoikit::cli {

// Declares that `option` sets `qualified_field`
// ("RobustTriangulationOptions::inlier_radius_px"); returns `option`.
CLI::Option* SetsField(CLI::Option* option, std::string qualified_field);

// The flag of `app`, or of the subcommands it ran, that sets `qualified_field`
// ("Struct::field"), e.g. "--pad"; empty when none does.
std::string FlagForField(const CLI::App& app, std::string_view qualified_field);

}  // namespace hoikit::cli
