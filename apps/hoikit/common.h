// What every subcommand shares: the common flags (--threads, --quiet, --verbose) and
// the mapping of errors to exit codes and one-line messages.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace hoikit::cli {

struct CommonFlags {
  int threads = 0;  // 0 = all cores
  bool quiet = false;
  bool verbose = false;
};

// Adds --threads, --quiet and --verbose to `app`.
void AddCommonFlags(CLI::App& app, CommonFlags* flags);

// Applies the flags (logging, thread limit). Call after parsing.
void ApplyCommonFlags(const CommonFlags& flags);

// Parses argv with `app` and runs `body`, mapping CLI11 errors to usage (exit 2),
// hoikit::Error to its category's exit code, std::filesystem::filesystem_error to 4 (I/O)
// with its path, and anything else to 1. Errors are one line on stderr: "hoikit
// <command>: <message>"; an option check's error names the flag that sets the field
// (option_names.h).
int RunGuarded(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace hoikit::cli
