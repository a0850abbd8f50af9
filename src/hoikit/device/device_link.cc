#include "hoikit/device/device_link.h"

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

// The most a host that does not read can make the link hold, bytes (a USB CDC
// device's buffer is smaller; beyond it lines are lost as on the real link).
constexpr std::size_t kMaxQueuedBytes = 64 * 1024;

bool IsReply(const char* line, std::size_t size) {
  return size >= 2 && !(line[0] == '0' && line[1] == ' ');
}

}  // namespace

void LinkFaultOptions::Check() const {
  HOIKIT_CHECK_OPTION(LinkFaultOptions, garble_rate, garble_rate >= 0 && garble_rate <= 1);
  HOIKIT_CHECK_OPTION(LinkFaultOptions, drop_rate, drop_rate >= 0 && drop_rate <= 1);
  HOIKIT_CHECK_OPTION(LinkFaultOptions, latency_ms, latency_ms >= 0 && latency_ms <= 10000);
}

DeviceLink::DeviceLink(const LinkFaultOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed, 701) {
  options_.Check();
}

void DeviceLink::Queue(const char* line, std::size_t size, std::uint64_t now_us) {
  ++counters_.lines;
  Pending pending;
  pending.due_us = now_us + static_cast<std::uint64_t>(options_.latency_ms) * 1000;
  pending.bytes.assign(line, size);
  if (IsReply(line, size)) {
    ++counters_.replies;
    // Both draws are made for every reply, so one rate does not shift the other's
    // stream.
    const bool drop = rng_.Uniform() < options_.drop_rate;
    const bool garble = rng_.Uniform() < options_.garble_rate;
    const int where = rng_.Below(static_cast<int>(size) - 1);  // never the '\n'
    const int replacement = rng_.Below(0x7E - 0x21);           // one of 93 others
    if (drop) {
      ++counters_.dropped;
      return;
    }
    if (garble) {
      ++counters_.garbled;
      char& byte = pending.bytes[where];
      char changed = static_cast<char>(0x21 + replacement);
      if (changed >= byte) ++changed;  // skip the byte that is there: 93 choices
      byte = changed;
    }
  }
  if (queued_bytes_ + size > kMaxQueuedBytes) {
    ++counters_.lost;
    return;
  }
  queued_bytes_ += size;
  queue_.push_back(std::move(pending));
}

void DeviceLink::Flush(std::uint64_t now_us, PseudoTerminal* pty) {
  while (!queue_.empty() && queue_.front().due_us <= now_us) {
    Pending& front = queue_.front();
    const std::size_t left = front.bytes.size() - front.sent;
    const std::size_t written = pty->Write(front.bytes.data() + front.sent, left);
    if (written == 0 && front.sent == 0) {
      // Nobody reads the port and its buffer is full: the line is lost, as a
      // microcontroller's serial output is when no host listens.
      ++counters_.lost;
      queued_bytes_ -= front.bytes.size();
      queue_.pop_front();
      continue;
    }
    front.sent += written;
    if (front.sent < front.bytes.size()) return;  // the rest of the line later
    queued_bytes_ -= front.bytes.size();
    queue_.pop_front();
  }
}

void DeviceLink::DiscardQueued() {
  counters_.lost += queue_.size();
  queue_.clear();
  queued_bytes_ = 0;
}

std::uint64_t DeviceLink::MicrosUntilDue(std::uint64_t now_us, std::uint64_t limit_us) const {
  if (queue_.empty()) return limit_us;
  const std::uint64_t due = queue_.front().due_us;
  if (due <= now_us) return 0;
  return due - now_us < limit_us ? due - now_us : limit_us;
}

}  // namespace hoikit
