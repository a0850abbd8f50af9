// The box's single actions, as the menu and the scripted `hoikit acquire light |
// rotate | home | status` run them.
#pragma once

#include <cstdint>
#include <string>

#include "hoikit/acquire/device_client.h"
#include "hoikit/pipeline/acquire_motion.h"

namespace hoikit {

// A panel's (or all panels') brightness. Throws Error(kUsage) when `percent` is
// outside 0-100 or `panel` is neither `all` nor one of the box's panels (named in
// the message).
void SetLight(DeviceClient& device, const std::string& panel, int percent);

// Rotates by `steps` motor steps (homing first when the box is not homed or has a
// fault), or with `home_only` drives home; returns the final status. Checks `motion`.
DeviceStatus MoveGripper(DeviceClient& device, std::int64_t steps, bool home_only,
                         const MotionOptions& motion);

// What the box says about itself: identity, status, one force reading, the counters.
struct DeviceState {
  std::string port;
  DeviceIdentity identity;
  DeviceStatus status;
  FsrReading forces;
  LinkCounters link;
};
DeviceState ReadDeviceState(DeviceClient& device);

// The force events of `STREAM rate_hz` (1-100 Hz) for `seconds`, then `STREAM 0`.
// Throws Error(kUsage) for a rate or duration out of range.
std::vector<FsrReading> StreamForces(DeviceClient& device, int rate_hz, double seconds);

}  // namespace hoikit
