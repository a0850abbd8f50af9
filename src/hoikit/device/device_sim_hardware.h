// The acquisition box's hardware as `hoikit device-sim` simulates it, behind the
// firmware core's Hardware interface:
// - clocks: the host's steady clock since the simulator started;
// - the stepper: every STEP pulse turns the gripper one step (an ideal motor and
//   driver: no lost steps) unless a stall is armed; the gripper's true angle is
//   2 pi * position / steps_per_rev about the pronation axis;
// - the home switch: closed from home_window steps below home up to home (position
//   0 modulo a revolution), so turning negative it closes at home exactly;
// - the FSRs: the box world's grasp forces at the true angle (device_grasp.h) with
//   the sensors' Gaussian noise, through the FSR's response (the inverse of the
//   power-law calibration, force_calibration.h) and a 12-bit ADC (rounded counts,
//   0-4095);
// - lights and the trigger line: their last values, and the count of rising edges;
// - the serial output: into the DeviceLink (faults, latency).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>

#include "hoikit/core/random.h"
#include "hoikit/device/device_link.h"
#include "hoikit/sim/box_world.h"
#include "hoikit_firmware.h"

namespace hoikit {

// The simulated sensors' calibrations: four slightly different curves, so that a
// host that applies the wrong sensor's curve is caught by the tests.
std::array<firmware::FsrCalibration, firmware::kSensors> SimulatedFsrCalibrations();

struct SimHardwareOptions {
  std::int32_t steps_per_rev = 3200;
  std::int64_t start_position = 400;  // steps from home at power-on
  std::int32_t home_window = 20;      // steps the switch stays closed below home
  std::array<firmware::FsrCalibration, firmware::kSensors> calibration =
      SimulatedFsrCalibrations();
};

class SimHardware : public firmware::Hardware {
 public:
  // `world` and `link` must outlive the hardware. Sensor noise is drawn from
  // (seed, stream 700).
  SimHardware(const BoxWorld& world, const SimHardwareOptions& options, DeviceLink* link,
              std::uint64_t seed);

  std::uint32_t Millis() override { return static_cast<std::uint32_t>(NowMicros() / 1000); }
  std::uint32_t Micros() override { return static_cast<std::uint32_t>(NowMicros()); }
  void EnableMotor(bool enabled) override { motor_enabled_ = enabled; }
  void SetDirection(bool positive) override { direction_ = positive ? 1 : -1; }
  void Step() override;
  bool AtHome() override;
  void ReadForceSensors(std::uint16_t counts[firmware::kSensors]) override;
  void SetLight(int panel, std::uint16_t duty) override { light_[panel] = duty; }
  void SetTrigger(bool high) override;
  std::uint8_t Faults() override;
  void WriteLine(const char* line, std::size_t size) override;

  // Microseconds since the simulator started (64 bits: never wraps).
  std::uint64_t NowMicros() const;

  // The next `steps_taken` steps turn the gripper; the one after is lost and the
  // driver reports a stall (once).
  void ArmStall(std::int64_t steps_taken);

  std::int64_t position() const { return position_; }  // true steps from home
  double angle_rad() const;                             // true, in [0, 2 pi)
  // The true normal forces at the last ReadForceSensors(), newtons.
  const std::array<double, firmware::kSensors>& last_true_forces_n() const {
    return last_true_forces_n_;
  }
  std::uint16_t light(int panel) const { return light_[panel]; }
  std::uint64_t trigger_edges() const { return trigger_edges_; }
  std::uint64_t stalls() const { return stalls_; }

 private:
  const BoxWorld& world_;
  SimHardwareOptions options_;
  DeviceLink* link_;
  Rng noise_;
  std::chrono::steady_clock::time_point boot_;
  std::int64_t position_;
  int direction_ = 1;
  bool motor_enabled_ = false;
  std::int64_t stall_countdown_ = -1;  // steps until the stall; -1: none armed
  std::uint8_t pending_faults_ = 0;
  std::uint64_t stalls_ = 0;
  std::array<std::uint16_t, firmware::kPanels> light_{};
  bool trigger_ = false;
  std::uint64_t trigger_edges_ = 0;
  std::array<double, firmware::kSensors> last_true_forces_n_{};
};

}  // namespace hoikit
