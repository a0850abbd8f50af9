// The acquisition box's firmware core: the device side of docs/protocol.md on any
// board that implements Hardware. The ESP32 sketch and `hoikit device-sim` both run
// this class; nothing in it allocates, throws or knows the platform.
//
// Use:
//   Device device(&hardware, config);
//   device.Begin();                         // once, at boot
//   loop: device.Receive(bytes, n);         // whatever came from the serial port
//         device.Poll();                    // as often as possible (steps, events)
//
// Poll() makes the motor's step pulses on time: every call emits the steps the
// motion profile says are due, so the pulse timing is the profile's to within the
// loop's period (about 10 us on an ESP32's loop(); device-sim sleeps until
// MicrosUntilNextEvent()).
//
// Requests (protocol.md "Requests") are answered inside Receive(); the reply to the
// last executed SEQ is kept and sent again, without executing, when the same SEQ
// arrives again (HELLO excepted: it is always executed and starts a new session).
#pragma once

#include <cstddef>
#include <cstdint>

#include "hoikit_fw/force_calibration.h"
#include "hoikit_fw/hardware.h"
#include "hoikit_fw/line_frame.h"
#include "hoikit_fw/line_reader.h"
#include "hoikit_fw/motion_profile.h"
#include "hoikit_fw/request.h"

namespace hoikit::firmware {

inline constexpr int kProtocolVersion = 1;
inline constexpr const char* kFirmwareVersion = "0.3.0";
inline constexpr double kMaxVelocity = 500.0;         // steps/s (ROT, HOME)
inline constexpr double kMaxAcceleration = 5000.0;    // steps/s^2 (ROT)
inline constexpr std::int32_t kMaxRotateSteps = 1000000;  // |STEPS| of one ROT
// Hz. An EVT F line is up to 75 bytes: 100 Hz use 65 % of a 115200-baud link, so
// replies still leave within a line's time (docs/protocol.md).
inline constexpr int kMaxStreamRate = 100;

struct DeviceConfig {
  const char* firmware_version = kFirmwareVersion;  // free text without spaces
  const char* serial = "HOIKIT-0000";      // unique id without spaces
  std::int32_t steps_per_rev = 3200;       // motor steps per gripper revolution
  const char* panel_names[kPanels] = {"left", "right", "top", "front"};
  const char* sensor_names[kSensors] = {"thumb", "index", "middle", "pinky"};
  FsrCalibration calibration[kSensors];
  // HOME: acceleration of its moves, steps/s^2; the switch is searched over
  // steps_per_rev * 9 / 8 steps in the negative direction after backing off
  // steps_per_rev / 50 steps when it starts on the switch.
  double home_acceleration = 2000.0;
  std::uint32_t trigger_pulse_us = 10000;  // TRIG's high time

  // True when every field can be used (names without spaces or commas, positive
  // geometry, valid calibrations).
  bool Valid() const;
};

// What the core has counted since Begin() (diagnostics; device-sim reports them).
struct DeviceCounters {
  std::uint32_t lines = 0;         // complete lines received (empty ones included)
  std::uint32_t requests = 0;      // requests executed
  std::uint32_t replays = 0;       // replies sent again for a repeated SEQ
  std::uint32_t frame_errors = 0;  // ERR 1 and ERR 2 sent with SEQ 0
  std::uint32_t rotations = 0;     // ROT motions started
  std::uint32_t homings = 0;       // HOME motions started
};

class Device {
 public:
  // `hardware` must outlive the device; `config` is copied and must be Valid().
  Device(Hardware* hardware, const DeviceConfig& config);

  // Puts the outputs in their safe state: lights off, trigger low, motor disabled.
  void Begin();

  // Bytes from the serial port, any number, any content.
  void Receive(const char* data, std::size_t size);

  // Steps, the end of motions (EVT DONE), the trigger pulse's end, force streaming.
  void Poll();

  // Microseconds until Poll() next has something to do (a step, the end of a
  // motion or pulse, a stream sample), at most `limit_us`; 0 when it is due.
  std::uint32_t MicrosUntilNextEvent(std::uint32_t limit_us) const;

  std::int32_t position() const { return position_; }  // steps, 0 = home
  // Where the running motion (phase) comes to rest; position() when idle.
  std::int32_t rest_position() const { return StopPosition(); }
  bool moving() const { return phase_ != Phase::kIdle; }
  bool homed() const { return homed_; }
  std::uint8_t faults() const { return faults_; }
  std::uint32_t trigger_count() const { return trigger_count_; }
  std::uint16_t light(int panel) const { return light_[panel]; }
  int stream_rate_hz() const { return stream_rate_hz_; }
  const DeviceCounters& counters() const { return counters_; }
  const DeviceConfig& config() const { return config_; }

 private:
  enum class Phase : std::uint8_t {
    kIdle,
    kRotate,       // ROT
    kHomeBackoff,  // HOME started on the switch: off it in the positive direction
    kHomeSeek,     // towards the switch; after its edge, braking past it
    kHomeReturn,   // back to the edge
  };

  void HandleLine(const char* line, std::size_t size);
  void Execute(const Request& request);
  void SendFrameError(int code, const char* text);
  void Send();  // writer_ finished and written

  // Requests (device_requests.cpp); each writes "OK …" or "ERR …" after the SEQ.
  void Hello(const Request& request);
  void Identify(const Request& request);
  void Light(const Request& request);
  void Rotate(const Request& request);
  void Home(const Request& request);
  void Stop(const Request& request);
  void Status(const Request& request);
  void ReadForces(const Request& request);
  void ForceCalibration(const Request& request);
  void Trigger(const Request& request);
  void Stream(const Request& request);
  void Fail(int code, const char* text);
  void AddForces();  // "t_ms RAW_1 … RAW_n N_1 … N_n"

  // Motion (device.cpp).
  void StartMotion(Phase phase, std::int32_t steps, double max_velocity,
                   double acceleration);
  void AdvanceMotion(std::uint32_t now_us);
  void FinishPhase();
  void EndMotion();  // idle, EVT DONE
  double MotionTime(std::uint32_t now_us) const;  // seconds since the phase began
  std::int32_t StopPosition() const;  // where the current motion comes to rest

  Hardware* hardware_;
  DeviceConfig config_;
  LineReader reader_;
  LineWriter writer_;
  DeviceCounters counters_;

  // The idempotence memory: the last executed SEQ (0: none) and its reply.
  std::uint16_t last_seq_ = 0;
  char last_reply_[kMaxLineBytes + 1] = {};
  std::size_t last_reply_size_ = 0;

  // Motion.
  Phase phase_ = Phase::kIdle;
  MotionProfile profile_;
  std::uint32_t phase_start_us_ = 0;
  std::int32_t direction_ = 1;       // +1 or -1
  std::int32_t steps_done_ = 0;      // of profile_
  std::int32_t position_ = 0;
  double velocity_limit_ = 0;        // of the running ROT / HOME
  double acceleration_ = 0;          // of the running motion (STOP brakes with it)
  bool stopping_ = false;            // STOP: no next phase
  bool home_found_ = false;
  bool homed_ = false;
  std::uint8_t faults_ = 0;

  std::uint16_t light_[kPanels] = {};

  bool trigger_high_ = false;
  std::uint32_t trigger_off_us_ = 0;
  std::uint32_t trigger_count_ = 0;

  int stream_rate_hz_ = 0;
  std::uint32_t stream_period_us_ = 0;
  std::uint32_t next_stream_us_ = 0;
};

}  // namespace hoikit::firmware
