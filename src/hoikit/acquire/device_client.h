// The host side of the device protocol (docs/protocol.md): numbered requests with a
// checksum, a timeout per attempt and retries with the same SEQ (the device executes
// a SEQ once and repeats its remembered reply), the handshake, and reconnection.
//
// Faults and what the client does with them:
//   garbled reply (wrong CRC/syntax) or `0 ERR 1|2` -> re-send at once, same SEQ
//   no reply within timeout                        -> re-send, same SEQ (up to retries)
//   retries exhausted, or the port is gone         -> disconnected: reopen the port and
//                                                     repeat HELLO until reconnect_s
//   reconnected                                    -> a query (STATUS, FSR, ID, LIGHT,
//                                                     TRIG, FSRCAL, STREAM) is sent
//                                                     again; a motion (ROT, HOME, STOP)
//                                                     throws DeviceReconnected, since
//                                                     only STATUS tells where the
//                                                     gripper is now
//   no handshake until reconnect_s                 -> Error(kIo): the device stopped
//                                                     answering
// Every fault is counted (LinkCounters).
//
// The first SEQ is drawn at random (unless options.first_seq is set) and SEQs go on
// increasing across reconnections, so a device that still remembers an earlier
// host's last SEQ never mistakes a new request for a repeat of it.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/acquire/device_types.h"
#include "hoikit/acquire/line_transport.h"
#include "hoikit/acquire/protocol_line.h"
#include "hoikit/core/error.h"

namespace hoikit {

struct DeviceClientOptions {
  double timeout_s = 0.25;   // wait for a reply per attempt (--timeout-ms), seconds
  int retries = 5;           // re-sends with the same SEQ before disconnecting
  double reconnect_s = 10.0;  // how long to keep reopening the port, seconds
  double reconnect_interval_s = 0.2;  // between two reopening attempts, seconds
  int first_seq = 0;  // 1..65535; 0 draws it at random

  void Check() const;
};

// An `ERR` reply to a request.
class DeviceError : public Error {
 public:
  DeviceError(int code, const std::string& request, const std::string& text,
              const std::string& port);
  int code() const { return code_; }

 private:
  int code_;
};

// A motion request (ROT, HOME, STOP) whose link was lost and re-established: it may
// or may not have been executed. Read STATUS and go on from a known position.
class DeviceReconnected : public Error {
 public:
  DeviceReconnected(const std::string& request, const std::string& port);
};

class DeviceClient {
 public:
  DeviceClient(TransportOpener opener, DeviceClientOptions options);

  // Opens the port, says HELLO and reads ID. Throws Error(kIo): the port cannot be
  // opened; nothing answers HELLO; the answer is not a hoikit box's (a wrong
  // handshake); the box speaks another protocol version.
  void Connect();

  const DeviceIdentity& identity() const { return identity_; }
  const LinkCounters& counters() const { return counters_; }
  const std::string& port_name() const { return port_name_; }

  DeviceStatus Status();
  // `panel` is one of identity().panels or "all"; percent in [0, 100].
  void SetLight(const std::string& panel, int percent);
  // Relative motion, motor steps (signed), at most `vmax` steps/s and `accel`
  // steps/s^2. Clears the DONE events received before it.
  MotionPlan Rotate(std::int64_t steps, int vmax, int accel);
  void Home(int vmax);
  std::int64_t Stop();  // the position where the deceleration started
  FsrReading ReadFsr();
  FsrCalibration ReadFsrCalibration(const std::string& sensor);
  TriggerPulse Trigger();
  // Force events `EVT F` at `rate_hz` (1-200; 0 stops).
  void Stream(int rate_hz);

  // Waits for the motion to end: for `EVT DONE` until `done_by`, then asks STATUS
  // until the gripper stands still, every `poll_s`, until `give_up_by`. Returns the
  // final STATUS. Throws Error(kIo) when it still moves at `give_up_by`.
  DeviceStatus WaitForMotion(SteadyClock::time_point done_by,
                             SteadyClock::time_point give_up_by, double poll_s = 0.05);
  // The next `EVT F` force sample (streaming), or nullopt at `deadline`.
  std::optional<FsrReading> NextForceSample(SteadyClock::time_point deadline);

 private:
  enum class Kind { kQuery, kMotion };

  // Sends a request and returns the values of its OK reply, with retries and
  // reconnection as described above. Throws DeviceError on an ERR reply.
  std::vector<std::string> Request(const std::string& verb,
                                   const std::vector<std::string>& args, Kind kind);
  // One request on the current link: the reply, or nullopt when the retries ran out
  // or the link broke (then the link is closed).
  std::optional<DeviceLine> Exchange(const std::string& verb,
                                     const std::vector<std::string>& args);
  // Reopens the port and repeats the handshake until reconnect_s has passed. Throws
  // Error(kIo) naming `request` when the device does not come back.
  void Reconnect(const std::string& request);
  // HELLO and ID on a freshly opened link.
  void Handshake();
  void Stash(DeviceLine event);
  std::optional<DeviceLine> TakeEvent(const std::string& name);
  std::optional<DeviceLine> WaitEvent(const std::string& name,
                                      SteadyClock::time_point deadline);

  TransportOpener opener_;
  DeviceClientOptions options_;
  std::unique_ptr<LineTransport> link_;
  std::string port_name_;
  DeviceIdentity identity_;
  LinkCounters counters_;
  int seq_ = 1;
  std::deque<DeviceLine> events_;  // the latest events, oldest first
};

}  // namespace hoikit
