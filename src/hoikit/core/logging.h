// Logging through spdlog, to stderr, so stdout stays free for results and --json.
#pragma once

#include <spdlog/spdlog.h>

namespace hoikit {

enum class Verbosity { kQuiet, kNormal, kVerbose };

// Sets up the process-wide logger (stderr, "[level] message"). Call once from main.
void InitLogging(Verbosity verbosity);

// True when --quiet was given: progress bars and info messages are off.
bool IsQuiet();

}  // namespace hoikit
