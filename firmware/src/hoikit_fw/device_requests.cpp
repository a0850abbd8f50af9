// The requests of docs/protocol.md "Requests": each checks its arguments and the
// device's state, acts, and writes "OK …" or "ERR CODE TEXT" after the SEQ that
// Device::HandleLine() has put in writer_. While the gripper moves, ROT and HOME are
// refused (ERR 5); everything else is answered.
#include <cmath>

#include "hoikit_fw/device.h"

namespace hoikit::firmware {
namespace {

constexpr const char* kDeviceName = "hoikit-box";

// Index of `field` among `names`, or of its 1-based number; -1 when neither.
int FindName(const Field& field, const char* const* names, int count) {
  for (int i = 0; i < count; ++i) {
    if (field.Equals(names[i])) return i;
  }
  std::int32_t number = 0;
  if (ParseInt(field, 1, count, &number)) return number - 1;
  return -1;
}

bool HasArgs(const Request& request, int count) {
  return request.num_args == count && !request.too_many_args;
}

}  // namespace

void Device::Execute(const Request& request) {
  const Field& verb = request.verb;
  if (verb.Equals("HELLO")) return Hello(request);
  if (verb.Equals("ID")) return Identify(request);
  if (verb.Equals("LIGHT")) return Light(request);
  if (verb.Equals("ROT")) return Rotate(request);
  if (verb.Equals("HOME")) return Home(request);
  if (verb.Equals("STOP")) return Stop(request);
  if (verb.Equals("STATUS")) return Status(request);
  if (verb.Equals("FSR")) return ReadForces(request);
  if (verb.Equals("FSRCAL")) return ForceCalibration(request);
  if (verb.Equals("TRIG")) return Trigger(request);
  if (verb.Equals("STREAM")) return Stream(request);
  Fail(3, "unknown verb");
}

void Device::Fail(int code, const char* text) {
  writer_.AddText("ERR").AddInt(code).AddText(text);
}

void Device::Hello(const Request& request) {
  std::int32_t version = 0;
  if (!HasArgs(request, 1) || !ParseInt(request.args[0], 0, 65535, &version)) {
    return Fail(4, "HELLO takes VERSION, an integer");
  }
  if (version != kProtocolVersion) {
    return Fail(7, "unsupported protocol version; this device speaks 1");
  }
  // A new session: the idempotence memory is forgotten (HandleLine() then keeps
  // this reply as the last one).
  last_seq_ = 0;
  writer_.AddText("OK").AddText(kDeviceName).AddInt(kProtocolVersion);
  writer_.AddText(config_.firmware_version).AddText(config_.serial);
}

void Device::Identify(const Request& request) {
  if (!HasArgs(request, 0)) return Fail(4, "ID takes no arguments");
  writer_.AddText("OK").AddText(kDeviceName).AddInt(kProtocolVersion);
  writer_.AddText(config_.firmware_version).AddText(config_.serial);
  writer_.AddInt(config_.steps_per_rev);
  writer_.AddText(config_.panel_names[0]);
  for (int i = 1; i < kPanels; ++i) writer_.AppendText(",").AppendText(config_.panel_names[i]);
  writer_.AddText(config_.sensor_names[0]);
  for (int i = 1; i < kSensors; ++i) {
    writer_.AppendText(",").AppendText(config_.sensor_names[i]);
  }
}

void Device::Light(const Request& request) {
  if (!HasArgs(request, 2)) return Fail(4, "LIGHT takes PANEL PERCENT");
  const bool all = request.args[0].Equals("all");
  const int panel = all ? 0 : FindName(request.args[0], config_.panel_names, kPanels);
  if (panel < 0) return Fail(4, "PANEL: a panel name from ID, or all");
  double percent = 0;
  if (!ParseReal(request.args[1], 0.0, 100.0, &percent)) {
    return Fail(4, "PERCENT: a number in 0-100");
  }
  const auto duty = static_cast<std::uint16_t>(std::lround(percent * (kLightFull / 100)));
  for (int i = 0; i < kPanels; ++i) {
    if (all || i == panel) {
      light_[i] = duty;
      hardware_->SetLight(i, duty);
    }
  }
  writer_.AddText("OK");
}

void Device::Rotate(const Request& request) {
  std::int32_t steps = 0;
  double velocity = 0, acceleration = 0;
  if (!HasArgs(request, 3)) return Fail(4, "ROT takes STEPS VMAX ACCEL");
  if (!ParseInt(request.args[0], -kMaxRotateSteps, kMaxRotateSteps, &steps)) {
    return Fail(4, "STEPS: an integer in -1000000..1000000");
  }
  if (!ParseReal(request.args[1], 0.0, kMaxVelocity, &velocity) || !(velocity > 0)) {
    return Fail(4, "VMAX: steps/s, 0 < VMAX <= 500");
  }
  if (!ParseReal(request.args[2], 0.0, kMaxAcceleration, &acceleration) ||
      !(acceleration > 0)) {
    return Fail(4, "ACCEL: steps/s^2, 0 < ACCEL <= 5000");
  }
  if (moving()) return Fail(5, "busy: the gripper is moving");
  if (faults_ & (kFaultStall | kFaultDriver)) {
    return Fail(6, "fault: see STATUS; HOME clears it");
  }
  if (!homed_) return Fail(8, "not homed: HOME first");
  ++counters_.rotations;
  velocity_limit_ = velocity;
  StartMotion(Phase::kRotate, steps, velocity, acceleration);
  writer_.AddText("OK").AddInt(position_ + steps);
  writer_.AddInt(std::lround(profile_.duration_s() * 1000.0));
}

void Device::Home(const Request& request) {
  double velocity = 0;
  if (!HasArgs(request, 1)) return Fail(4, "HOME takes VMAX");
  if (!ParseReal(request.args[0], 0.0, kMaxVelocity, &velocity) || !(velocity > 0)) {
    return Fail(4, "VMAX: steps/s, 0 < VMAX <= 500");
  }
  if (moving()) return Fail(5, "busy: the gripper is moving");
  faults_ = hardware_->Faults();  // HOME clears the latched faults
  if (faults_ & kFaultDriver) return Fail(6, "fault: the stepper driver reports a fault");
  ++counters_.homings;
  homed_ = false;
  home_found_ = false;
  velocity_limit_ = velocity;
  if (hardware_->AtHome()) {
    StartMotion(Phase::kHomeBackoff, config_.steps_per_rev / 50, velocity,
                config_.home_acceleration);
  } else {
    StartMotion(Phase::kHomeSeek, -(config_.steps_per_rev / 8 * 9), velocity,
                config_.home_acceleration);
  }
  writer_.AddText("OK");
}

void Device::Stop(const Request& request) {
  if (!HasArgs(request, 0)) return Fail(4, "STOP takes no arguments");
  if (moving() && !stopping_) {
    profile_ = profile_.StoppedAt(MotionTime(hardware_->Micros()), acceleration_);
    stopping_ = true;
  }
  writer_.AddText("OK").AddInt(StopPosition());
}

void Device::Status(const Request& request) {
  if (!HasArgs(request, 0)) return Fail(4, "STATUS takes no arguments");
  writer_.AddText("OK").AddInt(position_).AddInt(moving() ? 1 : 0).AddInt(homed_ ? 1 : 0);
  writer_.AddHex2(faults_).AddUint(hardware_->Millis());
}

void Device::ReadForces(const Request& request) {
  if (!HasArgs(request, 0)) return Fail(4, "FSR takes no arguments");
  writer_.AddText("OK");
  AddForces();
}

void Device::AddForces() {
  std::uint16_t counts[kSensors] = {};
  writer_.AddUint(hardware_->Millis());
  hardware_->ReadForceSensors(counts);
  for (int i = 0; i < kSensors; ++i) {
    if (counts[i] > kAdcMax) counts[i] = kAdcMax;
    writer_.AddUint(counts[i]);
  }
  for (int i = 0; i < kSensors; ++i) {
    writer_.AddFixed(CountsToNewtons(config_.calibration[i], counts[i]), 4);
  }
}

void Device::ForceCalibration(const Request& request) {
  if (!HasArgs(request, 1)) return Fail(4, "FSRCAL takes SENSOR");
  const int sensor = FindName(request.args[0], config_.sensor_names, kSensors);
  if (sensor < 0) return Fail(4, "SENSOR: a sensor name from ID, or its number 1-4");
  const FsrCalibration& c = config_.calibration[sensor];
  writer_.AddText("OK").AddText(request.args[0].data, request.args[0].size);
  writer_.AddFixed(c.a_n, 6).AddFixed(c.b, 6).AddUint(c.r0_counts);
}

void Device::Trigger(const Request& request) {
  if (!HasArgs(request, 0)) return Fail(4, "TRIG takes no arguments");
  ++trigger_count_;
  trigger_high_ = true;
  trigger_off_us_ = hardware_->Micros() + config_.trigger_pulse_us;
  hardware_->SetTrigger(true);
  writer_.AddText("OK").AddUint(trigger_count_).AddUint(hardware_->Millis());
}

void Device::Stream(const Request& request) {
  std::int32_t rate = 0;
  if (!HasArgs(request, 1) || !ParseInt(request.args[0], 0, kMaxStreamRate, &rate)) {
    return Fail(4, "RATE_HZ: an integer in 0-100");
  }
  stream_rate_hz_ = rate;
  stream_period_us_ = rate == 0 ? 0 : 1000000u / static_cast<std::uint32_t>(rate);
  next_stream_us_ = hardware_->Micros() + stream_period_us_;
  writer_.AddText("OK");
}

}  // namespace hoikit::firmware
