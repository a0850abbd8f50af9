// What the acquisition box reports (docs/protocol.md "Requests"), as values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hoikit {

// `ID`: identity and geometry.
struct DeviceIdentity {
  int protocol = 0;
  std::string firmware;  // free text without spaces
  std::string serial;    // a unique id
  int steps_per_rev = 0;  // motor steps per gripper revolution (after gearing)
  std::vector<std::string> panels;   // light panels, e.g. left,right,top,front
  std::vector<std::string> sensors;  // force sensors by finger, e.g. thumb,index,...
};

// Bits of `STATUS`'s FAULTS.
enum DeviceFault : unsigned {
  kFaultStall = 1u << 0,
  kFaultDriver = 1u << 1,
  kFaultFsrDisconnected = 1u << 2,
  kFaultBrownOut = 1u << 3,
};

// `STATUS`.
struct DeviceStatus {
  std::int64_t position = 0;  // motor steps, 0 = home
  bool moving = false;
  bool homed = false;
  unsigned faults = 0;     // DeviceFault bits
  std::uint32_t t_ms = 0;  // device milliseconds since boot (wrapping)
};

// "stall, driver fault", or "none".
std::string FaultNames(unsigned faults);

// `FSR`: one reading of every sensor, in DeviceIdentity::sensors order.
struct FsrReading {
  std::uint32_t t_ms = 0;
  std::vector<int> raw;           // 12-bit ADC counts, 0-4095
  std::vector<double> force_n;    // through each sensor's calibration curve, newtons
};

// `FSRCAL`: F = A (c / (4095 - c))^B for counts c in 1-4094, 0 N below R0 counts.
struct FsrCalibration {
  std::string sensor;
  double a_n = 0.0;  // newtons
  double b = 0.0;    // dimensionless exponent
  double r0 = 0.0;   // threshold, ADC counts
};

// `ROT`'s reply: where the motion ends and how long it takes.
struct MotionPlan {
  std::int64_t target = 0;  // absolute position at the end, motor steps
  double duration_s = 0.0;  // planned, seconds
};

// `TRIG`'s reply.
struct TriggerPulse {
  std::uint32_t index = 0;  // triggers since boot, from 1
  std::uint32_t t_ms = 0;
};

// Every fault of the link, counted (the acquisition summary reports them).
struct LinkCounters {
  int requests = 0;       // requests sent (each counted once, however often retried)
  int retries = 0;        // re-sends with the same SEQ
  int timeouts = 0;       // attempts that got no reply within the timeout
  int garbled = 0;        // lines with a wrong checksum or syntax, either way
  int device_errors = 0;  // ERR replies to a request
  int reconnects = 0;     // port reopened and handshake repeated
};

}  // namespace hoikit
