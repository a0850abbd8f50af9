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
  if (status.moving) {
    status = device.WaitForMotion(
        SteadyClock::now(),
        SteadyClock::now() + std::chrono::seconds(static_cast<int>(
                                 2.0 * device.identity().steps_per_rev / motion.max_velocity + 5)));
  }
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

std::vector<FsrReading> StreamForces(DeviceClient& device, int rate_hz, double seconds) {
  if (rate_hz < 1 || rate_hz > 100) {
    ThrowUsage(fmt::format("--rate = {} Hz is outside [1, 100]", rate_hz),
               "the box streams at most 100 Hz at 115200 baud (docs/protocol.md)");
  }
  if (!(seconds > 0 && seconds <= 3600)) {
    ThrowUsage(fmt::format("--seconds = {} is outside (0, 3600]", seconds));
  }
  std::vector<FsrReading> samples;
  device.Stream(rate_hz);
  const auto end = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                            std::chrono::duration<double>(seconds));
  while (std::optional<FsrReading> sample = device.NextForceSample(end)) {
    samples.push_back(std::move(*sample));
  }
  device.Stream(0);
  return samples;
}

}  // namespace hoikit
