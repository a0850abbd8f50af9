// What the device core needs from the board: clocks, the stepper driver's STEP/DIR/EN
// lines, the home switch, the four FSR ADC channels, the LED panels' PWM, the
// cameras' trigger line and the serial port. The ESP32 sketch
// (firmware/esp32/hoikit_box/) implements it with the Arduino API; `hoikit
// device-sim` with a simulated motor, the box world's grasp forces and a
// pseudo-terminal.
//
// Every call is made from the core's Receive() and Poll(), on one thread (the
// Arduino loop()); none may block for long: Step() is one pulse (a few
// microseconds), WriteLine() queues or drops a line when the port is full.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hoikit::firmware {

inline constexpr int kPanels = 4;   // LED panels
inline constexpr int kSensors = 4;  // fingertip FSRs
inline constexpr std::uint16_t kLightFull = 10000;  // PWM duty unit: 0.01 %

// STATUS's fault bits (docs/protocol.md).
inline constexpr std::uint8_t kFaultStall = 0x01;
inline constexpr std::uint8_t kFaultDriver = 0x02;
inline constexpr std::uint8_t kFaultFsrDisconnected = 0x04;
inline constexpr std::uint8_t kFaultBrownOut = 0x08;

class Hardware {
 public:
  virtual ~Hardware() = default;

  // Time since boot, wrapping at 2^32 (ms: 49.7 days, us: 71.6 minutes).
  virtual std::uint32_t Millis() = 0;
  virtual std::uint32_t Micros() = 0;

  // The stepper driver: EN, DIR and one STEP pulse. Positive = the gripper's
  // positive rotation about the pronation axis.
  virtual void EnableMotor(bool enabled) = 0;
  virtual void SetDirection(bool positive) = 0;
  virtual void Step() = 0;

  // True while the home switch is closed. The switch closes when the gripper
  // reaches home turning in the negative direction; its edge is position 0.
  virtual bool AtHome() = 0;

  // One 12-bit reading (0-4095) of every FSR, in the order of the sensor names.
  virtual void ReadForceSensors(std::uint16_t counts[kSensors]) = 0;

  // A panel's PWM duty in 0-kLightFull (0-100.00 %).
  virtual void SetLight(int panel, std::uint16_t duty) = 0;

  // The cameras' trigger line.
  virtual void SetTrigger(bool high) = 0;

  // Fault bits seen by the hardware since the last call (the core latches them):
  // kFaultStall when the driver saw the last Step() not taken (a stall detector);
  // kFaultDriver, kFaultFsrDisconnected, kFaultBrownOut as far as the board can
  // tell. A board without a detector returns 0 for it.
  virtual std::uint8_t Faults() = 0;

  // Sends one whole line, '\n' included (at most kMaxLineBytes).
  virtual void WriteLine(const char* line, std::size_t size) = 0;
};

}  // namespace hoikit::firmware
