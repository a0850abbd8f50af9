// Ceres reports through Google's glog, which writes straight to stderr ("WARNING:
// Logging before InitGoogleLogging() ..." and lines such as "W1217 ...
// trust_region_minimizer.cc:770] Step failed to evaluate"), outside hoikit's messages.
// The adjustments judge Ceres' results from its Solver::Summary, so its warnings are
// diagnostics: routed here into hoikit's logger (core/logging.h) at debug level
// (`-v` shows them, prefixed "ceres"); errors at warning level; a fatal check still
// aborts with glog's message.
#pragma once

namespace hoikit {

// Initialises glog for the process (no log files, nothing on stderr below FATAL) and
// forwards its messages to spdlog's default logger. Call once, first thing in main;
// later calls do nothing. `program` is argv[0].
void RouteCeresLogging(const char* program);

}  // namespace hoikit
