// The serial link of `hoikit device-sim` from device to host, with the faults a
// real link has (docs/firmware.md "Fault injection"): each reply (a line whose SEQ
// is not 0) is dropped with probability drop_rate, or else has one byte replaced
// with probability garble_rate (a printable byte other than the one there, never
// '\n', so the host sees one line with a wrong checksum); every line, events
// included, leaves latency_ms after the device wrote it. Draws come from one seeded
// stream, so a seed and the same requests give the same faults.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "hoikit/core/random.h"
#include "hoikit/device/device_pty.h"

namespace hoikit {

struct LinkFaultOptions {
  double garble_rate = 0.0;  // probability, 0-1, per reply
  double drop_rate = 0.0;    // probability, 0-1, per reply
  int latency_ms = 0;        // every line's delay, milliseconds (0-10000)

  void Check() const;
};

// What the simulated link did to the device's lines (device-sim's summary; the host's
// own count is acquire/device_types.h's LinkCounters).
struct SimulatedLinkCounters {
  std::uint64_t lines = 0;     // lines the device wrote
  std::uint64_t replies = 0;   // of which replies (SEQ != 0)
  std::uint64_t garbled = 0;   // replies sent with one byte changed
  std::uint64_t dropped = 0;   // replies not sent (drop_rate)
  std::uint64_t lost = 0;      // lines lost: the host's buffer full, or a disconnect
};

class DeviceLink {
 public:
  DeviceLink(const LinkFaultOptions& options, std::uint64_t seed);

  // A line from the device (with its '\n') at `now_us` (the simulator's clock).
  void Queue(const char* line, std::size_t size, std::uint64_t now_us);

  // Writes the lines that are due by `now_us` to `pty`, in order. A line the
  // terminal takes in part is finished later; one it takes nothing of (no host
  // reads and its buffer is full) is lost.
  void Flush(std::uint64_t now_us, PseudoTerminal* pty);

  // Forgets every line not yet sent (the port was closed).
  void DiscardQueued();

  // Microseconds until the next queued line is due; `limit_us` when none is.
  std::uint64_t MicrosUntilDue(std::uint64_t now_us, std::uint64_t limit_us) const;

  const SimulatedLinkCounters& counters() const { return counters_; }

 private:
  struct Pending {
    std::uint64_t due_us = 0;
    std::string bytes;
    std::size_t sent = 0;  // bytes already written
  };

  LinkFaultOptions options_;
  Rng rng_;
  std::deque<Pending> queue_;
  std::size_t queued_bytes_ = 0;
  SimulatedLinkCounters counters_;
};

}  // namespace hoikit
