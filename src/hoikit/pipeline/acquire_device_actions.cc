#include "hoikit/pipeline/acquire_device_actions.h"

#include <fmt/format.h>

#include <algorithm>

#include "hoikit/core/error.h"

namespace hoikit {

void SetLight(DeviceClient& device, const std::string& panel, int percent) {
  if (percent < 0 || percent > 100) {
    ThrowUsage(fmt::format("light: {} % is outside 0-100", percent));
  }
  const std::vector<std::string>& panels = device.identity().panels;
  if (panel != "all" && std::find(panels.begin(), panels.end(), panel) == panels.end()) {
    ThrowUsage(fmt::format("light: the box has no panel `{}`", panel),
               fmt::format("its panels are {} (or all)", fmt::join(panels, ", ")));
  }
  device.SetLight(panel, percent);
}

DeviceStatus MoveGripper(DeviceClient& device, std::int64_t steps, bool home_only,
                         const MotionOptions& motion) {
  motion.Check();
  MotionStats stats;
  DeviceStatus status = device.Status();
  if (home_only || !status.homed || status.faults != 0) {
    status = HomeGripper(device, motion, &stats);
  }
  if (!home_only && steps != 0) status = RotateGripper(device, steps, motion, &stats);
  return status;
}

DeviceState ReadDeviceState(DeviceClient& device) {
  DeviceState state;
  state.status = device.Status();
  state.forces = device.ReadFsr();
  state.port = device.port_name();
  state.identity = device.identity();
  state.link = device.counters();
  return state;
}

}  // namespace hoikit
