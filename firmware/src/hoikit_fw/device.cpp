// The device core's line handling, motion and periodic work; the requests are in
// device_requests.cpp.
#include "hoikit_fw/device.h"

#include <cstring>

namespace hoikit::firmware {
namespace {

bool IsName(const char* text) {
  if (text == nullptr || *text == '\0') return false;
  for (; *text != '\0'; ++text) {
    const auto c = static_cast<unsigned char>(*text);
    if (c <= 0x20 || c >= 0x7F || c == ',' || c == '*') return false;
  }
  return true;
}

// Signed distance from `from` to `to` on the wrapping microsecond clock.
std::int32_t MicrosFrom(std::uint32_t from, std::uint32_t to) {
  return static_cast<std::int32_t>(to - from);
}

}  // namespace

bool DeviceConfig::Valid() const {
  if (!IsName(firmware_version) || !IsName(serial)) return false;
  if (steps_per_rev < 50 || steps_per_rev > 1000000) return false;
  for (int i = 0; i < kPanels; ++i) {
    if (!IsName(panel_names[i]) || std::strcmp(panel_names[i], "all") == 0) return false;
  }
  for (int i = 0; i < kSensors; ++i) {
    if (!IsName(sensor_names[i]) || !calibration[i].Valid()) return false;
  }
  return home_acceleration > 0 && home_acceleration <= kMaxAcceleration &&
         trigger_pulse_us > 0 && trigger_pulse_us < 1000000;
}

Device::Device(Hardware* hardware, const DeviceConfig& config)
    : hardware_(hardware), config_(config) {}

void Device::Begin() {
  for (int i = 0; i < kPanels; ++i) {
    light_[i] = 0;
    hardware_->SetLight(i, 0);
  }
  hardware_->SetTrigger(false);
  hardware_->EnableMotor(false);
  faults_ = hardware_->Faults();
}

void Device::Receive(const char* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    switch (reader_.Push(data[i])) {
      case LineReader::Event::kLine:
        ++counters_.lines;
        HandleLine(reader_.line(), reader_.size());
        break;
      case LineReader::Event::kTooLong:
        ++counters_.lines;
        SendFrameError(2, "line too long");
        break;
      case LineReader::Event::kNone:
        break;
    }
  }
}

void Device::HandleLine(const char* line, std::size_t size) {
  std::size_t body_size = 0;
  switch (CheckFrame(line, size, &body_size)) {
    case FrameStatus::kEmpty:
      return;
    case FrameStatus::kMissingChecksum:
      SendFrameError(1, "checksum missing");
      return;
    case FrameStatus::kBadChecksum:
      SendFrameError(1, "checksum");
      return;
    case FrameStatus::kOk:
      break;
  }
  Request request;
  if (!ParseRequest(line, body_size, &request)) {
    SendFrameError(2, "syntax");
    return;
  }
  if (request.seq == last_seq_ && !request.verb.Equals("HELLO")) {
    ++counters_.replays;
    hardware_->WriteLine(last_reply_, last_reply_size_);
    return;
  }
  writer_.Clear();
  writer_.AddUint(request.seq);
  Execute(request);
  std::size_t reply_size = 0;
  const char* reply = writer_.Finish(&reply_size);
  if (reply == nullptr) {  // cannot happen with valid names; never send half a line
    writer_.Clear();
    writer_.AddUint(request.seq).AddText("ERR 4 reply too long");
    reply = writer_.Finish(&reply_size);
  }
  ++counters_.requests;
  last_seq_ = request.seq;
  std::memcpy(last_reply_, reply, reply_size);
  last_reply_size_ = reply_size;
  hardware_->WriteLine(reply, reply_size);
}

void Device::SendFrameError(int code, const char* text) {
  ++counters_.frame_errors;
  writer_.Clear();
  writer_.AddUint(0).AddText("ERR").AddInt(code).AddText(text);
  Send();
}

void Device::Send() {
  std::size_t size = 0;
  const char* line = writer_.Finish(&size);
  if (line != nullptr) hardware_->WriteLine(line, size);
}

void Device::Poll() {
  const std::uint32_t now = hardware_->Micros();
  if (phase_ != Phase::kIdle) AdvanceMotion(now);
  faults_ |= hardware_->Faults();
  if (trigger_high_ && MicrosFrom(trigger_off_us_, now) >= 0) {
    hardware_->SetTrigger(false);
    trigger_high_ = false;
  }
  if (stream_period_us_ != 0 && MicrosFrom(next_stream_us_, now) >= 0) {
    writer_.Clear();
    writer_.AddUint(0).AddText("EVT F");
    AddForces();
    Send();
    next_stream_us_ += stream_period_us_;
    // Late by more than a period (a long request, a slow port): skip, keep the rate.
    if (MicrosFrom(next_stream_us_, now) > 0) next_stream_us_ = now + stream_period_us_;
  }
}

std::uint32_t Device::MicrosUntilNextEvent(std::uint32_t limit_us) const {
  const std::uint32_t now = hardware_->Micros();
  std::int64_t wait = limit_us;
  const auto consider = [&wait](std::int64_t us) {
    if (us < wait) wait = us < 0 ? 0 : us;
  };
  if (phase_ != Phase::kIdle) {
    const double next_s = steps_done_ < profile_.steps()
                              ? profile_.StepTime(steps_done_ + 1)
                              : profile_.duration_s();
    const double elapsed_s = MotionTime(now);
    consider(static_cast<std::int64_t>((next_s - elapsed_s) * 1e6) + 1);
  }
  if (trigger_high_) consider(MicrosFrom(now, trigger_off_us_));
  if (stream_period_us_ != 0) consider(MicrosFrom(now, next_stream_us_));
  return static_cast<std::uint32_t>(wait);
}

double Device::MotionTime(std::uint32_t now_us) const {
  return static_cast<double>(now_us - phase_start_us_) * 1e-6;
}

void Device::StartMotion(Phase phase, std::int32_t steps, double max_velocity,
                         double acceleration) {
  phase_ = phase;
  direction_ = steps < 0 ? -1 : 1;
  const std::int32_t magnitude = steps < 0 ? -steps : steps;
  profile_ = MotionProfile::RestToRest(magnitude, max_velocity, acceleration);
  acceleration_ = acceleration;
  steps_done_ = 0;
  hardware_->EnableMotor(true);
  hardware_->SetDirection(direction_ > 0);
  phase_start_us_ = hardware_->Micros();
}

void Device::AdvanceMotion(std::uint32_t now_us) {
  const double t = MotionTime(now_us);
  std::int32_t due = profile_.StepsAt(t);
  while (steps_done_ < due) {
    hardware_->Step();
    const std::uint8_t faults = hardware_->Faults();
    faults_ |= faults;
    if (faults & (kFaultStall | kFaultDriver)) {
      EndMotion();  // the flagged step was not taken
      return;
    }
    ++steps_done_;
    position_ += direction_;
    if (phase_ == Phase::kHomeSeek && !home_found_ && hardware_->AtHome()) {
      // The switch's edge is home: brake past it, come back in kHomeReturn.
      home_found_ = true;
      position_ = 0;
      profile_ = profile_.StoppedAt(t, config_.home_acceleration);
      if (due > profile_.steps()) due = profile_.steps();
    }
  }
  if (steps_done_ >= profile_.steps() && t >= profile_.duration_s()) FinishPhase();
}

void Device::FinishPhase() {
  if (stopping_) {
    EndMotion();
    return;
  }
  switch (phase_) {
    case Phase::kHomeBackoff:
      if (hardware_->AtHome()) {  // still closed: a stuck switch
        faults_ |= kFaultStall;
        EndMotion();
        return;
      }
      home_found_ = false;
      StartMotion(Phase::kHomeSeek, -(config_.steps_per_rev / 8 * 9), velocity_limit_,
                  config_.home_acceleration);
      return;
    case Phase::kHomeSeek:
      if (!home_found_) {  // no switch within a revolution and an eighth
        faults_ |= kFaultStall;
        EndMotion();
        return;
      }
      StartMotion(Phase::kHomeReturn, -position_, velocity_limit_,
                  config_.home_acceleration);
      return;
    case Phase::kHomeReturn:
      homed_ = true;
      EndMotion();
      return;
    case Phase::kRotate:
    case Phase::kIdle:
      EndMotion();
      return;
  }
}

void Device::EndMotion() {
  phase_ = Phase::kIdle;
  stopping_ = false;
  writer_.Clear();
  writer_.AddUint(0).AddText("EVT DONE").AddInt(position_).AddUint(hardware_->Millis());
  Send();
}

std::int32_t Device::StopPosition() const {
  if (phase_ == Phase::kIdle) return position_;
  return position_ + direction_ * (profile_.steps() - steps_done_);
}

}  // namespace hoikit::firmware
