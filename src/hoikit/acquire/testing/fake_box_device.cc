#include "hoikit/acquire/testing/fake_box_device.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "hoikit/acquire/crc16.h"

namespace hoikit::testing {
namespace {

int CountVerb(const std::vector<std::string>& requests, const std::string& verb) {
  int n = 0;
  for (const std::string& r : requests) n += r.substr(0, r.find(' ')) == verb;
  return n;
}

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string Frame(const std::string& body) {
  char crc[8];
  std::snprintf(crc, sizeof(crc), "*%04X\n", Crc16CcittFalse(body));
  return body + crc;
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> fields;
  std::istringstream in(text);
  for (std::string f; in >> f;) fields.push_back(f);
  return fields;
}

bool ToInt(const std::string& text, long* value) {
  char* end = nullptr;
  *value = std::strtol(text.c_str(), &end, 10);
  return !text.empty() && *end == '\0';
}

// The trapezoidal profile's duration for `distance` steps (seconds).
double TrapezoidS(double distance, double vmax, double accel) {
  distance = std::abs(distance);
  if (distance * accel >= vmax * vmax) return distance / vmax + vmax / accel;
  return 2 * std::sqrt(distance / accel);
}

}  // namespace

FakeBoxDevice::FakeBoxDevice(FakeBoxOptions options) : options_(std::move(options)) {
  start_s_ = NowS();
  rng_ = 0x9e3779b97f4a7c15ULL * (options_.seed + 1);
  OpenTerminal();
  thread_ = std::thread([this] { Run(); });
}

FakeBoxDevice::~FakeBoxDevice() {
  stop_ = true;
  thread_.join();
  CloseTerminal();
  if (!options_.link.empty()) std::filesystem::remove(options_.link);
}

std::string FakeBoxDevice::port() const {
  std::lock_guard lock(mutex_);
  return options_.link.empty() ? pts_ : options_.link.string();
}

void FakeBoxDevice::OpenTerminal() {
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) {
    throw std::runtime_error("posix_openpt failed");
  }
  pts_ = ptsname(master_);
  termios tty{};
  tcgetattr(master_, &tty);
  cfmakeraw(&tty);
  tcsetattr(master_, TCSANOW, &tty);
  // Holding the slave open keeps the master readable while no host is connected.
  slave_ = open(pts_.c_str(), O_RDWR | O_NOCTTY);
  if (!options_.link.empty()) {
    const std::filesystem::path tmp = options_.link.string() + ".tmp";
    std::filesystem::remove(tmp);
    std::filesystem::create_symlink(pts_, tmp);
    std::filesystem::rename(tmp, options_.link);
  }
  in_.clear();
}

void FakeBoxDevice::CloseTerminal() {
  // The link goes first, as an unplugged USB node does: the kernel reuses pty numbers.
  if (!options_.link.empty() && master_ >= 0) std::filesystem::remove(options_.link);
  if (slave_ >= 0) close(slave_);
  if (master_ >= 0) close(master_);
  master_ = slave_ = -1;
}

bool FakeBoxDevice::Chance(double p) {
  if (p <= 0) return false;
  rng_ = rng_ * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(rng_ >> 11) * 0x1.0p-53 < p;
}

void FakeBoxDevice::GarbleReplies(int n) { std::lock_guard lock(mutex_); garble_ = n; }
void FakeBoxDevice::DropReplies(int n) { std::lock_guard lock(mutex_); drop_ = n; }
void FakeBoxDevice::IgnoreRequests(int n) { std::lock_guard lock(mutex_); ignore_ = n; }
void FakeBoxDevice::SetSilent(bool silent) { std::lock_guard lock(mutex_); silent_ = silent; }
void FakeBoxDevice::Disconnect(double pause_s) {
  std::lock_guard lock(mutex_);
  disconnect_pause_s_ = pause_s;
  reopen_at_s_ = -2;  // pending
}
void FakeBoxDevice::DisconnectAfter(int request, double pause_s, const std::string& verb) {
  std::lock_guard lock(mutex_);
  disconnect_after_ = request;
  disconnect_verb_ = verb;
  disconnect_pause_s_ = pause_s;
}
void FakeBoxDevice::StallNextMotion() { std::lock_guard lock(mutex_); stall_next_ = true; }

int FakeBoxDevice::Executed(const std::string& verb) const {
  std::lock_guard lock(mutex_);
  return CountVerb(executed_, verb);
}
std::vector<std::string> FakeBoxDevice::ExecutedRequests() const {
  std::lock_guard lock(mutex_);
  return executed_;
}
std::int64_t FakeBoxDevice::position() const {
  std::lock_guard lock(mutex_);
  return PositionNow();
}
int FakeBoxDevice::light(const std::string& panel) const {
  std::lock_guard lock(mutex_);
  const auto it = lights_.find(panel);
  return it == lights_.end() ? 0 : it->second;
}
int FakeBoxDevice::triggers() const {
  std::lock_guard lock(mutex_);
  return triggers_;
}

int FakeBoxDevice::RawAt(std::int64_t position, int sensor) {
  return 1000 + 100 * sensor + static_cast<int>(((position / 160) % 20 + 20) % 20) * 7;
}
double FakeBoxDevice::NewtonsAt(std::int64_t position, int sensor) {
  return RawAt(position, sensor) / 1000.0;
}

std::int64_t FakeBoxDevice::PositionNow() const {
  if (!moving_) return position_;
  const double span = motion_end_s_ - motion_start_s_;
  const double s = span <= 0 ? 1 : std::min(1.0, (NowS() - motion_start_s_) / span);
  return motion_from_ + std::llround(s * static_cast<double>(motion_to_ - motion_from_));
}

void FakeBoxDevice::Run() {
  while (!stop_) {
    {
      std::lock_guard lock(mutex_);
      Advance();
    }
    if (master_ < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    pollfd p{master_, POLLIN, 0};
    if (poll(&p, 1, 2) <= 0 || !(p.revents & POLLIN)) continue;
    char chunk[256];
    const ssize_t n = read(master_, chunk, sizeof(chunk));
    if (n <= 0) continue;
    std::lock_guard lock(mutex_);
    in_.append(chunk, static_cast<std::size_t>(n));
    for (std::size_t nl; master_ >= 0 && (nl = in_.find('\n')) != std::string::npos;) {
      const std::string line = in_.substr(0, nl);
      in_.erase(0, nl + 1);
      HandleLine(line);
    }
  }
}

void FakeBoxDevice::Advance() {
  const double now = NowS();
  if (reopen_at_s_ == -2) {  // Disconnect(): now
    CloseTerminal();
    reopen_at_s_ = disconnect_pause_s_ < 0 ? 1e300 : now + disconnect_pause_s_;
  }
  if (master_ < 0 && reopen_at_s_ >= 0 && now >= reopen_at_s_) {
    reopen_at_s_ = -1;
    OpenTerminal();
  }
  if (stream_period_s_ > 0 && master_ >= 0 && now >= next_sample_s_) {
    const double sampled_s = next_sample_s_;  // the sample's time, however late it is sent
    next_sample_s_ += stream_period_s_;
    std::string event = "0 EVT F " + std::to_string(std::lround((sampled_s - start_s_) * 1000));
    for (std::size_t s = 0; s < options_.sensors.size(); ++s) {
      event += " " + std::to_string(RawAt(PositionNow(), static_cast<int>(s)));
    }
    for (std::size_t s = 0; s < options_.sensors.size(); ++s) {
      char n[32];
      std::snprintf(n, sizeof(n), " %.4f", NewtonsAt(PositionNow(), static_cast<int>(s)));
      event += n;
    }
    Send(event);
  }
  if (moving_ && now >= motion_end_s_) {
    moving_ = false;
    position_ = motion_to_;
    if (motion_to_ == 0 && !homed_) homed_ = true;
    if (master_ >= 0) {
      Send("0 EVT DONE " + std::to_string(position_) + " " +
           std::to_string(static_cast<long>((now - start_s_) * 1000)));
    }
  }
}

void FakeBoxDevice::Send(const std::string& body) {
  std::string line = Frame(body);
  const bool event = body.rfind("0 EVT", 0) == 0;
  if (!event && (garble_ > 0 || Chance(options_.garble_rate))) {
    garble_ = std::max(0, garble_ - 1);
    line[line.size() / 2] = line[line.size() / 2] == 'X' ? 'Y' : 'X';
  }
  // A failed write: the host is gone, and it reconnects.
  if (master_ >= 0) (void)!write(master_, line.data(), line.size());
}

void FakeBoxDevice::HandleLine(const std::string& raw) {
  std::string line = raw;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (silent_) return;
  if (ignore_ > 0) {
    --ignore_;
    return;
  }
  const std::size_t star = line.rfind('*');
  char crc[8];
  if (star == std::string::npos ||
      (std::snprintf(crc, sizeof(crc), "%04X", Crc16CcittFalse(line.substr(0, star))),
       line.substr(star + 1) != crc)) {
    Send("0 ERR 1 checksum");
    return;
  }
  std::vector<std::string> fields = Split(line.substr(0, star));
  long seq = 0;
  if (fields.size() < 2 || !ToInt(fields[0], &seq) || seq < 1 || seq > 65535) {
    Send("0 ERR 2 syntax");
    return;
  }
  std::string reply;
  // A retry is not executed again; HELLO always is, and starts a new session
  // (docs/protocol.md "Reliability").
  if (seq == last_seq_ && fields[1] != "HELLO") {
    reply = last_reply_;
  } else {
    const std::string verb = fields[1];
    fields.erase(fields.begin(), fields.begin() + 2);
    reply = std::to_string(seq) + " " + Execute(static_cast<int>(seq), verb, fields);
    last_seq_ = static_cast<int>(seq);
    last_reply_ = reply;
    ++executed_count_;
    const int counted =
        disconnect_verb_.empty() ? executed_count_ : CountVerb(executed_, disconnect_verb_);
    if (disconnect_after_ > 0 && counted == disconnect_after_ &&
        (disconnect_verb_.empty() || verb == disconnect_verb_)) {
      disconnect_after_ = 0;
      CloseTerminal();
      reopen_at_s_ = disconnect_pause_s_ < 0 ? 1e300 : NowS() + disconnect_pause_s_;
      if (options_.reboot_on_disconnect) {
        position_ = 0;
        homed_ = moving_ = false;
        faults_ = 0;
        last_seq_ = -1;
      }
      return;
    }
  }
  if (drop_ > 0 || Chance(options_.drop_rate)) {
    drop_ = std::max(0, drop_ - 1);
    return;
  }
  Send(reply);
}

std::string FakeBoxDevice::Execute(int, const std::string& verb,
                                   const std::vector<std::string>& args) {
  std::string request = verb;
  for (const std::string& a : args) request += " " + a;
  executed_.push_back(request);
  const long t_ms = static_cast<long>((NowS() - start_s_) * 1000);
  long a0 = 0, a1 = 0, a2 = 0;
  if (verb == "HELLO") {
    if (args.size() != 1 || args[0] != "1") return "ERR 7 protocol 1 only";
    return "OK " + options_.identity + " " + std::to_string(options_.protocol) +
           " 0.1.0-fake " + options_.serial;
  }
  if (verb == "ID") {
    return fmt::format("OK {} {} 0.1.0-fake {} {} {} {}", options_.identity, options_.protocol,
                       options_.serial, options_.steps_per_rev, fmt::join(options_.panels, ","),
                       fmt::join(options_.sensors, ","));
  }
  if (verb == "STATUS") {
    char faults[16];
    std::snprintf(faults, sizeof(faults), "%X", faults_);
    return "OK " + std::to_string(PositionNow()) + " " + (moving_ ? "1" : "0") + " " +
           (homed_ ? "1" : "0") + " " + faults + " " + std::to_string(t_ms);
  }
  if (verb == "LIGHT") {
    if (args.size() != 2 || !ToInt(args[1], &a1) || a1 < 0 || a1 > 100) {
      return "ERR 4 PERCENT";
    }
    if (args[0] == "all") {
      for (const std::string& p : options_.panels) lights_[p] = static_cast<int>(a1);
    } else {
      bool known = false;
      for (const std::string& p : options_.panels) known |= p == args[0];
      if (!known) return "ERR 4 PANEL";
      lights_[args[0]] = static_cast<int>(a1);
    }
    return "OK";
  }
  if (verb == "ROT" || verb == "HOME") {
    const bool rot = verb == "ROT";
    if (args.size() != (rot ? 3u : 1u)) return "ERR 4 count";
    if (moving_) return "ERR 5 busy";
    if (rot && !ToInt(args[0], &a0)) return "ERR 4 STEPS";
    if (!ToInt(args[rot ? 1 : 0], &a1) || a1 <= 0 || a1 > 500) return "ERR 4 VMAX";
    if (rot && (!ToInt(args[2], &a2) || a2 <= 0 || a2 > 5000)) return "ERR 4 ACCEL";
    if (rot && !homed_) return "ERR 8 not homed";
    if (rot && faults_) return "ERR 6 fault";
    if (!rot) {
      faults_ = 0;
      homed_ = false;  // set again when it arrives
    }
    motion_from_ = position_;
    motion_to_ = rot ? position_ + a0 : 0;
    const double duration = TrapezoidS(static_cast<double>(motion_to_ - motion_from_),
                                       static_cast<double>(a1), rot ? a2 : 1500.0) *
                            options_.time_scale;
    if (rot && stall_next_) {
      stall_next_ = false;
      motion_to_ = position_ + a0 / 2;
      faults_ |= 1;
    }
    moving_ = true;
    motion_start_s_ = NowS();
    motion_end_s_ = motion_start_s_ + duration;
    if (!rot) return "OK";
    return "OK " + std::to_string(position_ + a0) + " " +
           std::to_string(std::lround(duration * 1000));
  }
  if (verb == "STOP") {
    position_ = PositionNow();
    if (moving_) {
      moving_ = false;
      Send("0 EVT DONE " + std::to_string(position_) + " " + std::to_string(t_ms));
    }
    return "OK " + std::to_string(position_);
  }
  if (verb == "FSR") {
    std::string reply = "OK " + std::to_string(t_ms);
    const std::int64_t p = PositionNow();
    for (std::size_t s = 0; s < options_.sensors.size(); ++s) {
      reply += " " + std::to_string(RawAt(p, static_cast<int>(s)));
    }
    for (std::size_t s = 0; s < options_.sensors.size(); ++s) {
      char n[32];
      std::snprintf(n, sizeof(n), " %.6f", NewtonsAt(p, static_cast<int>(s)));
      reply += n;
    }
    return reply;
  }
  if (verb == "FSRCAL") {
    if (args.size() != 1) return "ERR 4 SENSOR";
    return "OK " + args[0] + " 2.5 1.2 20";
  }
  if (verb == "TRIG") return "OK " + std::to_string(++triggers_) + " " + std::to_string(t_ms);
  if (verb == "STREAM") {
    if (args.size() != 1 || !ToInt(args[0], &a0) || a0 < 0 || a0 > 100) return "ERR 4 RATE_HZ";
    stream_period_s_ = a0 > 0 ? 1.0 / static_cast<double>(a0) : 0;
    next_sample_s_ = NowS();
    return "OK";
  }
  return "ERR 3 unknown verb";
}

}  // namespace hoikit::testing
