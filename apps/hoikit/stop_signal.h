// Ctrl-C for the commands that run until stopped (touch, handover, hands detect on a live
// source, device-sim): SIGINT and SIGTERM set one flag that the stage polls between frames,
// so the command ends after the current frame with its outputs complete.
#pragma once

#include <atomic>

namespace hoikit::cli {

// Installs the SIGINT and SIGTERM handlers (once per process) and returns the flag they set.
const std::atomic<bool>& StopOnInterrupt();

}  // namespace hoikit::cli
