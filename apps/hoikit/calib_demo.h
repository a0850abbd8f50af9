// The calibration part of `hoikit demo` (issue 3 §4): after the default session is
// simulated, calibrate, locate and compare it, and print one table per camera with
// seed 004's Tables 6.1 and 6.2 beside the ground-truth errors.
#pragma once

#include <functional>
#include <string>

namespace hoikit::cli {

// Runs `simulate` (with its stdout sent to stderr when `json`, so stdout holds only
// the JSON), then the stages on `session`. Returns the exit code: the simulation's if
// it failed, 3 when a camera failed a stage, else 0.
int RunDemoStages(const std::function<int()>& simulate, const std::string& session,
                  bool json);

}  // namespace hoikit::cli
