// A Hardware for the core's unit tests: a clock the test sets, a motor that counts
// pulses (and can stall at a given pulse), a home switch at physical position 0 mod
// one revolution, ADC counts the test sets, and every line the device writes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hoikit_fw/device.h"

namespace hoikit::firmware::testing {

class FakeHardware : public Hardware {
 public:
  std::uint32_t Millis() override { return static_cast<std::uint32_t>(now_us / 1000); }
  std::uint32_t Micros() override { return static_cast<std::uint32_t>(now_us); }
  void EnableMotor(bool enabled) override { motor_enabled = enabled; }
  void SetDirection(bool positive) override { direction_positive = positive; }
  void Step() override;
  bool AtHome() override;
  void ReadForceSensors(std::uint16_t counts[kSensors]) override;
  void SetLight(int panel, std::uint16_t duty) override { light[panel] = duty; }
  void SetTrigger(bool high) override;
  std::uint8_t Faults() override;
  void WriteLine(const char* line, std::size_t size) override {
    lines.emplace_back(line, size);
  }

  // Lines written since the last call, and forgets them.
  std::vector<std::string> TakeLines();

  std::uint64_t now_us = 1000000;  // the device booted a second ago
  std::int64_t physical_position = 0;  // steps the motor has really turned
  std::int64_t pulses = 0;
  std::int32_t steps_per_rev = 3200;
  std::int32_t home_window = 20;       // steps below 0 (mod rev) the switch stays closed
  bool has_switch = true;
  std::int64_t stall_at_pulse = -1;    // this pulse (1-based) and later ones are lost
  bool motor_enabled = false;
  bool direction_positive = true;
  std::uint16_t adc[kSensors] = {};
  std::uint16_t light[kPanels] = {};
  bool trigger = false;
  int trigger_edges = 0;
  std::vector<std::uint64_t> step_times_us;  // the time of every pulse taken
  std::vector<std::string> lines;

 private:
  std::uint8_t pending_faults_ = 0;
};

// "BODY*CCCC\n" for `body`.
std::string Frame(const std::string& body);

// Advances the clock in `tick_us` steps for `duration_us`, polling the device.
void RunFor(Device& device, FakeHardware& hardware, std::uint64_t duration_us,
            std::uint64_t tick_us = 50);

// Sends one framed request and returns the lines written in reply to it.
std::vector<std::string> Send(Device& device, FakeHardware& hardware,
                              const std::string& body);

// Polls (in 50 us ticks) until the device is idle or `limit_us` passed.
void RunUntilIdle(Device& device, FakeHardware& hardware,
                  std::uint64_t limit_us = 60000000);

}  // namespace hoikit::firmware::testing
