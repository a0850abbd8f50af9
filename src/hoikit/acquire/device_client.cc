#include "hoikit/acquire/device_client.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <thread>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

constexpr std::size_t kMaxStashedEvents = 256;
// A request whose link breaks this often in a row is not retried further.
constexpr int kMaxReconnectsPerRequest = 3;

int RandomFirstSeq() {
  const auto ticks = static_cast<std::uint64_t>(
      SteadyClock::now().time_since_epoch().count());
  return static_cast<int>((ticks ^ (static_cast<std::uint64_t>(getpid()) << 17)) % 65535) + 1;
}

}  // namespace

void DeviceClientOptions::Check() const {
  HOIKIT_CHECK_OPTION(DeviceClientOptions, timeout_s, timeout_s > 0 && timeout_s <= 60);
  HOIKIT_CHECK_OPTION(DeviceClientOptions, retries, retries >= 0 && retries <= 100);
  HOIKIT_CHECK_OPTION(DeviceClientOptions, reconnect_s, reconnect_s >= 0);
  HOIKIT_CHECK_OPTION(DeviceClientOptions, reconnect_interval_s,
                      reconnect_interval_s > 0);
  HOIKIT_CHECK_OPTION(DeviceClientOptions, first_seq,
                      first_seq >= 0 && first_seq <= 65535);
}

DeviceError::DeviceError(int code, const std::string& request, const std::string& text,
                         const std::string& port)
    : Error(ErrorKind::kIo,
            fmt::format("the device refused `{}`: error {} ({})", request, code, text),
            {port}),
      code_(code) {}

DeviceReconnected::DeviceReconnected(const std::string& request, const std::string& port)
    : Error(ErrorKind::kIo,
            fmt::format("the link was lost during `{}` and re-established", request),
            {port}) {}

DeviceClient::DeviceClient(TransportOpener opener, DeviceClientOptions options)
    : opener_(std::move(opener)), options_(options) {
  options_.Check();
  seq_ = options_.first_seq > 0 ? options_.first_seq : RandomFirstSeq();
}

void DeviceClient::Connect() {
  link_ = opener_();
  port_name_ = link_->Name();
  Handshake();
}

std::optional<DeviceLine> DeviceClient::Exchange(const std::string& verb,
                                                 const std::vector<std::string>& args) {
  if (!link_) return std::nullopt;
  const int seq = seq_;
  const std::string line = FrameLine(RequestBody(seq, verb, args));
  try {
    for (int attempt = 0; attempt <= options_.retries; ++attempt) {
      if (attempt > 0) ++counters_.retries;
      link_->Write(line);
      const auto deadline =
          SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                   std::chrono::duration<double>(options_.timeout_s));
      for (;;) {
        const std::optional<std::string> raw = link_->ReadLine(deadline);
        if (!raw) {
          ++counters_.timeouts;
          break;
        }
        DeviceLine reply = ParseDeviceLine(*raw);
        if (reply.problem != LineProblem::kNone) {
          ++counters_.garbled;  // perhaps our reply: ask again at once
          break;
        }
        if (reply.kind == DeviceLineKind::kEvent) {
          Stash(std::move(reply));
          continue;
        }
        if (reply.seq == 0 && reply.kind == DeviceLineKind::kError) {
          ++counters_.garbled;  // the device could not read our line
          break;
        }
        if (reply.seq != seq) continue;  // a late reply to an earlier attempt
        seq_ = NextSeq(seq);
        return reply;
      }
    }
  } catch (const Error&) {
    // The port is gone; the caller reconnects.
  }
  seq_ = NextSeq(seq);  // the device may have executed it: never reuse this SEQ
  link_.reset();
  return std::nullopt;
}

std::vector<std::string> DeviceClient::Request(const std::string& verb,
                                               const std::vector<std::string>& args,
                                               Kind kind) {
  ++counters_.requests;
  const std::string request = RequestBody(0, verb, args).substr(2);
  for (int reconnects = 0;; ++reconnects) {
    if (std::optional<DeviceLine> reply = Exchange(verb, args)) {
      if (reply->kind == DeviceLineKind::kError) {
        ++counters_.device_errors;
        throw DeviceError(reply->error_code, request, reply->error_text, port_name_);
      }
      return std::move(reply->values);
    }
    if (reconnects == kMaxReconnectsPerRequest) {
      ThrowIo(fmt::format("the device stopped answering `{}`: the link broke {} times "
                          "in a row",
                          request, reconnects + 1),
              {port_name_});
    }
    Reconnect(request);
    if (kind == Kind::kMotion) throw DeviceReconnected(request, port_name_);
  }
}

void DeviceClient::Reconnect(const std::string& request) {
  link_.reset();
  const std::string expected_serial = identity_.serial;
  const auto deadline = SteadyClock::now() +
                        std::chrono::duration_cast<SteadyClock::duration>(
                            std::chrono::duration<double>(options_.reconnect_s));
  std::string last_error = "no attempt";
  do {
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.reconnect_interval_s));
    try {
      link_ = opener_();
      Handshake();
    } catch (const Error& e) {
      last_error = e.message();
      link_.reset();
      continue;
    }
    if (identity_.serial != expected_serial) {
      ThrowIo(fmt::format("a different device answers (serial {}, was {})",
                          identity_.serial, expected_serial),
              {port_name_}, "reconnect the acquisition box this session started with");
    }
    ++counters_.reconnects;
    return;
  } while (SteadyClock::now() < deadline);
  ThrowIo(fmt::format("the device stopped answering: no reply to `{}` in {} attempts of "
                      "{:.0f} ms, and reopening the port for {:.1f} s failed ({})",
                      request, options_.retries + 1, options_.timeout_s * 1000,
                      options_.reconnect_s, last_error),
          {port_name_}, "check the cable and the box's power, then --resume");
}

void DeviceClient::Stash(DeviceLine event) {
  events_.push_back(std::move(event));
  if (events_.size() > kMaxStashedEvents) events_.pop_front();
}

std::optional<DeviceLine> DeviceClient::TakeEvent(const std::string& name) {
  const auto it = std::find_if(events_.begin(), events_.end(),
                               [&](const DeviceLine& e) { return e.event == name; });
  if (it == events_.end()) return std::nullopt;
  DeviceLine event = std::move(*it);
  events_.erase(it);
  return event;
}

std::optional<DeviceLine> DeviceClient::WaitEvent(const std::string& name,
                                                  SteadyClock::time_point deadline) {
  if (std::optional<DeviceLine> event = TakeEvent(name)) return event;
  if (!link_) return std::nullopt;
  try {
    while (std::optional<std::string> raw = link_->ReadLine(deadline)) {
      DeviceLine line = ParseDeviceLine(*raw);
      if (line.problem != LineProblem::kNone) {
        ++counters_.garbled;
      } else if (line.kind == DeviceLineKind::kEvent) {
        if (line.event == name) return line;
        Stash(std::move(line));
      }  // a late reply: nothing waits for it any more
    }
  } catch (const Error&) {
    link_.reset();  // the next request reconnects
  }
  return std::nullopt;
}

DeviceStatus DeviceClient::WaitForMotion(SteadyClock::time_point done_by,
                                         SteadyClock::time_point give_up_by,
                                         double poll_s) {
  WaitEvent("DONE", done_by);
  const auto poll = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(poll_s));
  for (;;) {
    const DeviceStatus status = Status();
    if (!status.moving) return status;
    if (SteadyClock::now() >= give_up_by) {
      ThrowIo(fmt::format("the gripper is still moving (at {} steps) long after the "
                          "planned end of its motion",
                          status.position),
              {port_name_}, "check the stepper driver and the gripper for a jam");
    }
    WaitEvent("DONE", std::min(SteadyClock::now() + poll, give_up_by));
  }
}

}  // namespace hoikit
