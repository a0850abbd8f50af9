#include "hoikit/device/device_sim_hardware.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hoikit/device/device_grasp.h"

namespace hoikit {

std::array<firmware::FsrCalibration, firmware::kSensors> SimulatedFsrCalibrations() {
  // A = 5 N at mid-scale and B = 1.1 put 10 N (the sensors' range) at 2672 counts
  // and 0.1 N at 113. One count is 1 mN at 0.1 N, 5.4 mN at 5 N and 12 mN at 10 N,
  // so the ADC's rounding (count / sqrt(12): at most 3.4 mN) adds at most 1.5 % to
  // the 20 mN sensor noise.
  return {firmware::FsrCalibration{5.0, 1.10, 20}, firmware::FsrCalibration{4.6, 1.05, 18},
          firmware::FsrCalibration{5.4, 1.15, 22}, firmware::FsrCalibration{4.8, 1.08, 20}};
}

SimHardware::SimHardware(const BoxWorld& world, const SimHardwareOptions& options,
                         DeviceLink* link, std::uint64_t seed)
    : world_(world),
      options_(options),
      link_(link),
      noise_(seed, 700),
      boot_(std::chrono::steady_clock::now()),
      position_(options.start_position) {}

std::uint64_t SimHardware::NowMicros() const {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::steady_clock::now() - boot_)
                                        .count());
}

void SimHardware::Step() {
  if (stall_countdown_ == 0) {
    stall_countdown_ = -1;
    pending_faults_ |= firmware::kFaultStall;
    ++stalls_;
    return;
  }
  if (stall_countdown_ > 0) --stall_countdown_;
  if (motor_enabled_) position_ += direction_;
}

bool SimHardware::AtHome() {
  const std::int64_t rev = options_.steps_per_rev;
  const std::int64_t phase = ((position_ % rev) + rev) % rev;
  return phase == 0 || phase >= rev - options_.home_window;
}

double SimHardware::angle_rad() const {
  const std::int64_t rev = options_.steps_per_rev;
  const std::int64_t phase = ((position_ % rev) + rev) % rev;
  return 2 * std::numbers::pi * static_cast<double>(phase) / static_cast<double>(rev);
}

void SimHardware::ReadForceSensors(std::uint16_t counts[firmware::kSensors]) {
  const GraspForces forces =
      GraspForcesAtAngle(world_, angle_rad(), world_.options.forces, &noise_);
  for (int i = 0; i < firmware::kSensors; ++i) {
    last_true_forces_n_[i] = forces.normal_n[i];
    const double real_counts = firmware::ForceToCounts(options_.calibration[i],
                                                       forces.reading_n[i]);
    counts[i] = static_cast<std::uint16_t>(
        std::clamp<long>(std::lround(real_counts), 0, firmware::kAdcMax));
  }
}

void SimHardware::SetTrigger(bool high) {
  if (high && !trigger_) ++trigger_edges_;
  trigger_ = high;
}

std::uint8_t SimHardware::Faults() {
  const std::uint8_t faults = pending_faults_;
  pending_faults_ = 0;
  return faults;
}

void SimHardware::WriteLine(const char* line, std::size_t size) {
  link_->Queue(line, size, NowMicros());
}

void SimHardware::ArmStall(std::int64_t steps_taken) {
  stall_countdown_ = steps_taken < 0 ? 0 : steps_taken;
}

}  // namespace hoikit
