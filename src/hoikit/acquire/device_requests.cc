// The handshake and the typed requests of DeviceClient: what each sends and how its
// reply's values are read (docs/protocol.md "Requests").
#include <charconv>
#include <fmt/format.h>

#include "hoikit/acquire/device_client.h"

namespace hoikit {
namespace {

class ReplyValues {
 public:
  ReplyValues(const std::vector<std::string>& values, std::string request,
              std::string port)
      : values_(values), request_(std::move(request)), port_(std::move(port)) {}

  void ExpectCount(std::size_t count) const {
    if (values_.size() != count) {
      Malformed(fmt::format("{} values where {} were expected", values_.size(), count));
    }
  }
  const std::string& Text(std::size_t i, const char* field) const {
    if (i >= values_.size()) Malformed(std::string(field) + " is missing");
    return values_[i];
  }
  std::int64_t Integer(std::size_t i, const char* field, int base = 10) const {
    const std::string& text = Text(i, field);
    std::int64_t value = 0;
    const auto [end, ec] =
        std::from_chars(text.data(), text.data() + text.size(), value, base);
    if (ec != std::errc() || end != text.data() + text.size()) {
      Malformed(fmt::format("{} `{}` is not an integer", field, text));
    }
    return value;
  }
  double Real(std::size_t i, const char* field) const {
    const std::string& text = Text(i, field);
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
      Malformed(fmt::format("{} `{}` is not a number", field, text));
    }
    return value;
  }
  std::vector<std::string> List(std::size_t i, const char* field) const {
    std::vector<std::string> items;
    const std::string& text = Text(i, field);
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = text.find(',', start);
      items.push_back(text.substr(start, comma - start));
      if (items.back().empty()) Malformed(fmt::format("{} `{}` has an empty name", field, text));
      if (comma == std::string::npos) return items;
      start = comma + 1;
    }
  }

 private:
  [[noreturn]] void Malformed(const std::string& what) const {
    ThrowIo(fmt::format("malformed reply to `{}`: {}", request_, what), {port_},
            "the firmware does not follow docs/protocol.md");
  }

  const std::vector<std::string>& values_;
  std::string request_;
  std::string port_;
};

std::uint32_t DeviceMs(const ReplyValues& v, std::size_t i) {
  return static_cast<std::uint32_t>(v.Integer(i, "t_ms"));
}

// `t_ms RAW_1 ... RAW_n N_1 ... N_n` (the FSR reply and the F event).
FsrReading ForceReading(const ReplyValues& v, std::size_t n) {
  v.ExpectCount(1 + 2 * n);
  FsrReading reading;
  reading.t_ms = DeviceMs(v, 0);
  for (std::size_t i = 0; i < n; ++i) {
    reading.raw.push_back(static_cast<int>(v.Integer(1 + i, "RAW")));
    reading.force_n.push_back(v.Real(1 + n + i, "N"));
  }
  return reading;
}

}  // namespace

void DeviceClient::Handshake() {
  port_name_ = link_->Name();
  link_->DiscardInput();
  const std::string hint = "check --port: a hoikit box answers `HELLO 1` (docs/protocol.md)";
  std::optional<DeviceLine> hello;
  // A second try with the next SEQ: a box that remembers this SEQ from an earlier host
  // repeats that host's reply instead.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int garbled_before = counters_.garbled;
    hello = Exchange("HELLO", {std::to_string(kProtocolVersion)});
    if (!hello && counters_.garbled > garbled_before) {
      ThrowIo("not a hoikit device: it answers HELLO with lines that are not the "
              "protocol's (no valid checksum or syntax)",
              {port_name_}, hint);
    }
    if (!hello) {
      ThrowIo(fmt::format("no answer to HELLO in {} attempts of {:.0f} ms",
                          options_.retries + 1, options_.timeout_s * 1000),
              {port_name_}, "not a hoikit device, or the box is not powered");
    }
    if (hello->kind == DeviceLineKind::kError) {
      if (hello->error_code == static_cast<int>(DeviceErrorCode::kUnsupportedVersion)) {
        ThrowIo(fmt::format("the box does not speak protocol version {}: {}",
                            kProtocolVersion, hello->error_text),
                {port_name_}, "update the firmware or hoikit so that they match");
      }
      ThrowIo(fmt::format("the box refused HELLO: error {} ({})", hello->error_code,
                          hello->error_text),
              {port_name_}, hint);
    }
    if (!hello->values.empty() && hello->values[0] == "hoikit-box") break;
    if (attempt == 1) {
      ThrowIo(fmt::format("not a hoikit acquisition box: it answered HELLO with `{}`",
                          hello->body),
              {port_name_}, hint);
    }
  }
  const ReplyValues hv(hello->values, "HELLO", port_name_);
  const std::int64_t protocol = hv.Integer(1, "PROTOCOL");
  if (protocol != kProtocolVersion) {
    ThrowIo(fmt::format("the box speaks protocol version {}, hoikit speaks {}", protocol,
                        kProtocolVersion),
            {port_name_}, "update the firmware or hoikit so that they match");
  }
  const std::optional<DeviceLine> id = Exchange("ID", {});
  if (!id || id->kind != DeviceLineKind::kOk) {
    ThrowIo("the box answered HELLO but not ID", {port_name_}, hint);
  }
  const ReplyValues v(id->values, "ID", port_name_);
  v.ExpectCount(7);
  DeviceIdentity identity;
  identity.protocol = static_cast<int>(v.Integer(1, "PROTOCOL"));
  identity.firmware = v.Text(2, "FIRMWARE");
  identity.serial = v.Text(3, "SERIAL");
  identity.steps_per_rev = static_cast<int>(v.Integer(4, "STEPS_PER_REV"));
  identity.panels = v.List(5, "PANELS");
  identity.sensors = v.List(6, "SENSORS");
  if (identity.steps_per_rev <= 0) {
    ThrowIo("malformed reply to `ID`: STEPS_PER_REV must be positive", {port_name_});
  }
  identity_ = std::move(identity);
}

DeviceStatus DeviceClient::Status() {
  const std::vector<std::string> values = Request("STATUS", {}, Kind::kQuery);
  const ReplyValues v(values, "STATUS", port_name_);
  v.ExpectCount(5);
  DeviceStatus status;
  status.position = v.Integer(0, "POSITION");
  status.moving = v.Integer(1, "MOVING") != 0;
  status.homed = v.Integer(2, "HOMED") != 0;
  status.faults = static_cast<unsigned>(v.Integer(3, "FAULTS", 16));
  status.t_ms = DeviceMs(v, 4);
  return status;
}

void DeviceClient::SetLight(const std::string& panel, int percent) {
  Request("LIGHT", {panel, std::to_string(percent)}, Kind::kQuery);
}

MotionPlan DeviceClient::Rotate(std::int64_t steps, int vmax, int accel) {
  while (TakeEvent("DONE")) {
  }
  const std::string request = fmt::format("ROT {} {} {}", steps, vmax, accel);
  const std::vector<std::string> values =
      Request("ROT", {std::to_string(steps), std::to_string(vmax), std::to_string(accel)},
              Kind::kMotion);
  const ReplyValues v(values, request, port_name_);
  v.ExpectCount(2);
  return {v.Integer(0, "TARGET"), static_cast<double>(v.Integer(1, "DURATION_MS")) / 1000};
}

void DeviceClient::Home(int vmax) {
  while (TakeEvent("DONE")) {
  }
  Request("HOME", {std::to_string(vmax)}, Kind::kMotion);
}

std::int64_t DeviceClient::Stop() {
  const std::vector<std::string> values = Request("STOP", {}, Kind::kMotion);
  return ReplyValues(values, "STOP", port_name_).Integer(0, "POSITION");
}

FsrReading DeviceClient::ReadFsr() {
  const std::vector<std::string> values = Request("FSR", {}, Kind::kQuery);
  const ReplyValues v(values, "FSR", port_name_);
  return ForceReading(v, identity_.sensors.size());
}

FsrCalibration DeviceClient::ReadFsrCalibration(const std::string& sensor) {
  const std::vector<std::string> values = Request("FSRCAL", {sensor}, Kind::kQuery);
  const ReplyValues v(values, "FSRCAL " + sensor, port_name_);
  v.ExpectCount(4);
  return {v.Text(0, "SENSOR"), v.Real(1, "A"), v.Real(2, "B"), v.Real(3, "R0")};
}

TriggerPulse DeviceClient::Trigger() {
  const std::vector<std::string> values = Request("TRIG", {}, Kind::kQuery);
  const ReplyValues v(values, "TRIG", port_name_);
  v.ExpectCount(2);
  return {static_cast<std::uint32_t>(v.Integer(0, "INDEX")), DeviceMs(v, 1)};
}

void DeviceClient::Stream(int rate_hz) {
  Request("STREAM", {std::to_string(rate_hz)}, Kind::kQuery);
}

std::optional<FsrReading> DeviceClient::NextForceSample(SteadyClock::time_point deadline) {
  const std::optional<DeviceLine> event = WaitEvent("F", deadline);
  if (!event) return std::nullopt;
  const ReplyValues v(event->values, "EVT F", port_name_);
  return ForceReading(v, identity_.sensors.size());
}

}  // namespace hoikit
