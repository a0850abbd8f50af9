// A small fake acquisition box for tests: it answers the device protocol
// (docs/protocol.md) on a pseudo-terminal (posix_openpt) from a thread of the test, with
// faults injected on request: garbled or dropped replies, silence, a disconnection
// (the pseudo-terminal closed and a new one opened, the symbolic link re-pointed), a
// stall, a wrong handshake. It is not the firmware (firmware/, `hoikit device-sim`):
// motion is linear in time and the forces are a function of the position, so that
// tests can predict every value.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace hoikit::testing {

struct FakeBoxOptions {
  std::string identity = "hoikit-box";  // anything else: a wrong handshake
  int protocol = 1;
  std::string serial = "FAKE-0001";
  int steps_per_rev = 3200;
  std::vector<std::string> panels = {"left", "right", "top", "front"};
  std::vector<std::string> sensors = {"thumb", "index", "middle", "pinky"};
  // Motion time is the trapezoidal profile's, times this (0: motions end at once).
  double time_scale = 1.0;
  // When set, the port is also this symbolic link, re-pointed on reconnection.
  std::filesystem::path link;
  // A disconnection reboots the box (not homed, position 0, SEQ memory lost).
  bool reboot_on_disconnect = false;
  // Random faults, like hoikit device-sim's --garble-rate and --drop-rate: each reply
  // garbled, each reply dropped with this probability (a seeded generator).
  double garble_rate = 0.0;
  double drop_rate = 0.0;
  unsigned seed = 1;
};

class FakeBoxDevice {
 public:
  explicit FakeBoxDevice(FakeBoxOptions options = {});
  ~FakeBoxDevice();
  FakeBoxDevice(const FakeBoxDevice&) = delete;
  FakeBoxDevice& operator=(const FakeBoxDevice&) = delete;

  // The path the host opens: options.link when set, else the pseudo-terminal.
  std::string port() const;

  // Faults, applied to the next replies the box sends.
  void GarbleReplies(int n);   // one character of each reply changed
  void DropReplies(int n);     // requests executed, replies never sent
  void IgnoreRequests(int n);  // lines read and dropped unexecuted
  void SetSilent(bool silent);  // reads and drops everything
  // Closes the pseudo-terminal (the host's reads fail) and opens a new one
  // `pause_s` later (re-pointing options.link). Closed for good when pause_s < 0.
  void Disconnect(double pause_s);
  // Disconnects as soon as the request number `request` has been executed (counted
  // over the box's life, from 1; only requests of `verb` when it is given), before its
  // reply is sent. Counting one verb keeps a test independent of how often a loaded
  // host polls STATUS.
  void DisconnectAfter(int request, double pause_s, const std::string& verb = "");
  // The next motion stops halfway with the stall fault set.
  void StallNextMotion();

  // What it executed: each request once per SEQ (repeats are not counted).
  int Executed(const std::string& verb) const;
  std::vector<std::string> ExecutedRequests() const;  // "ROT 160 300 1500", ...
  std::int64_t position() const;
  int light(const std::string& panel) const;
  int triggers() const;
  // The forces the box reports at `position`: raw counts and newtons per sensor.
  static int RawAt(std::int64_t position, int sensor);
  static double NewtonsAt(std::int64_t position, int sensor);

 private:
  void OpenTerminal();
  void CloseTerminal();
  void Run();
  void HandleLine(const std::string& line);
  std::string Execute(int seq, const std::string& verb,
                      const std::vector<std::string>& args);
  void Send(const std::string& body);
  void Advance();  // motion progress
  std::int64_t PositionNow() const;

  FakeBoxOptions options_;
  mutable std::mutex mutex_;
  int master_ = -1, slave_ = -1;
  std::string pts_;
  std::string in_;
  std::atomic<bool> stop_{false};
  std::thread thread_;

  // Faults.
  int garble_ = 0, drop_ = 0, ignore_ = 0;
  std::uint64_t rng_ = 1;
  bool Chance(double p);
  bool silent_ = false;
  int disconnect_after_ = 0;
  std::string disconnect_verb_;  // empty: every request counts
  double disconnect_pause_s_ = 0;
  double reopen_at_s_ = -1;  // seconds on the box's clock; < 0: open
  bool stall_next_ = false;

  // State.
  std::int64_t position_ = 0;
  bool homed_ = false;
  unsigned faults_ = 0;
  bool moving_ = false;
  std::int64_t motion_from_ = 0, motion_to_ = 0;
  double motion_start_s_ = 0, motion_end_s_ = 0;
  std::map<std::string, int> lights_;
  int triggers_ = 0;
  double stream_period_s_ = 0, next_sample_s_ = 0;  // STREAM
  int executed_count_ = 0;
  int last_seq_ = -1;
  std::string last_reply_;
  std::vector<std::string> executed_;
  double start_s_ = 0;
};

}  // namespace hoikit::testing
