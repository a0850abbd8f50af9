#include "hoikit/pipeline/acquire_motion.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>

#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {
namespace {

SteadyClock::time_point After(double seconds) {
  return SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                  std::chrono::duration<double>(seconds));
}

// Trapezoidal profile time for `distance` steps (seconds).
double ProfileSeconds(double distance, double vmax, double accel) {
  distance = std::abs(distance);
  if (distance * accel >= vmax * vmax) return distance / vmax + vmax / accel;
  return 2 * std::sqrt(distance / accel);
}

}  // namespace

void MotionOptions::Check() const {
  if (max_velocity < 1 || max_velocity > 500) {
    ThrowUsage(fmt::format("--max-velocity = {} steps/s is outside [1, 500]", max_velocity),
               "the box's stepper moves at 1-500 steps/s (docs/protocol.md, ROT)");
  }
  if (accel < 1 || accel > 5000) {
    ThrowUsage(fmt::format("--accel = {} steps/s^2 is outside [1, 5000]", accel),
               "docs/protocol.md, ROT");
  }
  if (!(event_margin_s >= 0)) ThrowUsage("MotionOptions::event_margin_s must be >= 0");
  if (max_attempts < 1) ThrowUsage("MotionOptions::max_attempts must be >= 1");
}

DeviceStatus HomeGripper(DeviceClient& device, const MotionOptions& options,
                         MotionStats* stats) {
  const auto start = SteadyClock::now();
  const int rev = device.identity().steps_per_rev;
  DeviceStatus before = device.Status();
  if (before.moving) {  // a motion of an earlier run (killed) or before a reconnection
    before = device.WaitForMotion(SteadyClock::now(),
                                  After(2.0 * rev / options.max_velocity + 5.0));
  }
  ++stats->homings;  // counted before it is sent: a reconnection may lose only the reply
  device.Home(options.max_velocity);
  const double expected =
      ProfileSeconds(static_cast<double>(before.position), options.max_velocity, options.accel);
  const DeviceStatus status =
      device.WaitForMotion(After(expected + options.event_margin_s),
                           After(2.0 * rev / options.max_velocity + 5.0));
  stats->seconds += SecondsSince(start);
  return status;
}

DeviceStatus RotateGripper(DeviceClient& device, std::int64_t steps,
                           const MotionOptions& options, MotionStats* stats) {
  const auto start = SteadyClock::now();
  ++stats->motions;
  const MotionPlan plan = device.Rotate(steps, options.max_velocity, options.accel);
  const DeviceStatus status = device.WaitForMotion(
      After(plan.duration_s + options.event_margin_s), After(2 * plan.duration_s + 5.0));
  stats->seconds += SecondsSince(start);
  return status;
}

DeviceStatus MoveTo(DeviceClient& device, std::int64_t target, const MotionOptions& options,
                    MotionStats* stats) {
  std::string last_problem;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    if (attempt > 0) ++stats->recoveries;
    try {
      DeviceStatus status = device.Status();
      if (status.moving) {  // a motion from before a reconnection
        status = device.WaitForMotion(SteadyClock::now(),
                                      After(2.0 * device.identity().steps_per_rev /
                                                options.max_velocity + 5.0));
      }
      if (!status.homed || status.faults != 0 || status.position > target) {
        status = HomeGripper(device, options, stats);
        if (status.faults != 0 || !status.homed) {
          last_problem = "homing left the fault " + FaultNames(status.faults);
          continue;
        }
      }
      if (status.position != target) {
        status = RotateGripper(device, target - status.position, options, stats);
      }
      if (status.position == target && status.faults == 0) return status;
      if (status.faults & kFaultStall) ++stats->stalls;
      last_problem = fmt::format("stopped at {} with the fault {}", status.position,
                                 FaultNames(status.faults));
    } catch (const DeviceReconnected& e) {
      last_problem = e.message();
    } catch (const DeviceError& e) {
      const auto code = static_cast<DeviceErrorCode>(e.code());
      if (code != DeviceErrorCode::kBusy && code != DeviceErrorCode::kFault &&
          code != DeviceErrorCode::kNotHomed) {
        throw;
      }
      last_problem = e.message();
    }
  }
  ThrowIo(fmt::format("the gripper did not reach position {} in {} attempts: {}", target,
                      options.max_attempts, last_problem),
          {device.port_name()}, "check the gripper for a jam, then --resume");
}

}  // namespace hoikit
