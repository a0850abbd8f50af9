// Moving the gripper and knowing where it is (docs/protocol.md ROT, HOME, STATUS): each
// motion waits for its end (the DONE event, or STATUS once its planned time has
// passed), and MoveTo reaches an absolute position from wherever the gripper is after
// a fault or a reconnection, always approaching it forwards, from home or from a
// lower position, as an uninterrupted acquisition does (the gear's backlash is then
// taken up the same way).
#pragma once

#include <cstdint>

#include "hoikit/acquire/device_client.h"

namespace hoikit {

struct MotionOptions {
  int max_velocity = 300;  // steps/s, 1-500 (the protocol's VMAX)
  int accel = 1500;        // steps/s^2, 1-5000 (the protocol's ACCEL)
  // Waited past a motion's planned end for its DONE event before asking STATUS.
  double event_margin_s = 0.3;
  int max_attempts = 3;  // motions tried per target before giving up (MoveTo)

  // Error(kUsage) in the command line's words: "--max-velocity = 600 steps/s is
  // outside [1, 500] ...".
  void Check() const;
};

// What the motions cost and how often a target needed a second attempt.
struct MotionStats {
  // Requests sent (retries of one request with its SEQ count once): the box executes
  // each at most once, also when a disconnection lost its reply.
  int motions = 0;     // ROT requests
  int homings = 0;     // HOME requests
  int recoveries = 0;  // attempts repeated after a reconnection, fault or stall
  int stalls = 0;      // motions that ended short with the stall fault
  double seconds = 0;  // wall time in motion requests and waiting
};

// HOME and wait (after the end of a motion still running); returns the status at home.
DeviceStatus HomeGripper(DeviceClient& device, const MotionOptions& options,
                         MotionStats* stats);
// ROT by `steps` (signed) and wait; returns the status where it stopped.
DeviceStatus RotateGripper(DeviceClient& device, std::int64_t steps,
                           const MotionOptions& options, MotionStats* stats);
// Reaches the absolute position `target` (motor steps, >= 0) from a known position:
// STATUS first; home when not homed, faulted or past the target; then one forward
// motion. Repeats after a reconnection, a fault or a stall, up to max_attempts, then
// throws Error(kIo).
DeviceStatus MoveTo(DeviceClient& device, std::int64_t target, const MotionOptions& options,
                    MotionStats* stats);

}  // namespace hoikit
