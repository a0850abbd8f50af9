#include "fake_hardware.h"

#include <cstdio>

#include "hoikit_fw/crc16.h"

namespace hoikit::firmware::testing {

void FakeHardware::Step() {
  ++pulses;
  if (stall_at_pulse > 0 && pulses >= stall_at_pulse) {
    pending_faults_ |= kFaultStall;
    return;
  }
  physical_position += direction_positive ? 1 : -1;
  step_times_us.push_back(now_us);
}

bool FakeHardware::AtHome() {
  if (!has_switch) return false;
  const std::int64_t phase =
      ((physical_position % steps_per_rev) + steps_per_rev) % steps_per_rev;
  return phase == 0 || phase >= steps_per_rev - home_window;
}

void FakeHardware::ReadForceSensors(std::uint16_t counts[kSensors]) {
  for (int i = 0; i < kSensors; ++i) counts[i] = adc[i];
}

void FakeHardware::SetTrigger(bool high) {
  if (high && !trigger) ++trigger_edges;
  trigger = high;
}

std::uint8_t FakeHardware::Faults() {
  const std::uint8_t faults = pending_faults_;
  pending_faults_ = 0;
  return faults;
}

std::vector<std::string> FakeHardware::TakeLines() {
  std::vector<std::string> taken;
  taken.swap(lines);
  return taken;
}

std::string Frame(const std::string& body) {
  char crc[8];
  std::snprintf(crc, sizeof(crc), "*%04X\n", Crc16(body.data(), body.size()));
  return body + crc;
}

void RunFor(Device& device, FakeHardware& hardware, std::uint64_t duration_us,
            std::uint64_t tick_us) {
  const std::uint64_t end = hardware.now_us + duration_us;
  while (hardware.now_us < end) {
    hardware.now_us += tick_us;
    device.Poll();
  }
}

std::vector<std::string> Send(Device& device, FakeHardware& hardware,
                              const std::string& body) {
  hardware.TakeLines();
  const std::string line = Frame(body);
  device.Receive(line.data(), line.size());
  return hardware.TakeLines();
}

void RunUntilIdle(Device& device, FakeHardware& hardware, std::uint64_t limit_us) {
  const std::uint64_t end = hardware.now_us + limit_us;
  device.Poll();
  while (device.moving() && hardware.now_us < end) {
    hardware.now_us += 50;
    device.Poll();
  }
}

}  // namespace hoikit::firmware::testing
