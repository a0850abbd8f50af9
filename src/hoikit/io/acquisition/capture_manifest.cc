#include "hoikit/io/acquisition/capture_manifest.h"

#include <cassert>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

using nlohmann::json;

constexpr const char* kManifestFormat = "hoikit-capture";
constexpr int kFormatVersion = 1;

class LineReader {
 public:
  LineReader(const json& object, std::string file, int line)
      : object_(object), file_(std::move(file)), line_(line) {}

  const json& Key(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) ThrowBadInput("missing key", {file_, line_, key});
    return *it;
  }
  std::int64_t Integer(const char* key) const {
    const json& v = Key(key);
    if (!v.is_number_integer()) ThrowBadInput("not an integer", {file_, line_, key});
    return v.get<std::int64_t>();
  }
  int Int(const char* key, std::int64_t min, std::int64_t max) const {
    const std::int64_t v = Integer(key);
    if (v < min || v > max) {
      ThrowBadInput("out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]",
                    {file_, line_, key});
    }
    return static_cast<int>(v);
  }
  std::uint32_t Unsigned32(const char* key) const {
    const std::int64_t v = Integer(key);
    if (v < 0 || v > 0xFFFFFFFFLL) ThrowBadInput("not an unsigned 32-bit count", {file_, line_, key});
    return static_cast<std::uint32_t>(v);
  }
  double Real(const char* key) const {
    const json& v = Key(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      ThrowBadInput("not a finite number", {file_, line_, key});
    }
    return v.get<double>();
  }
  std::string String(const char* key) const {
    const json& v = Key(key);
    if (!v.is_string()) ThrowBadInput("not a string", {file_, line_, key});
    return v.get<std::string>();
  }
  std::vector<std::string> Strings(const char* key) const {
    const json& v = Key(key);
    if (!v.is_array() || v.empty()) ThrowBadInput("not a list of names", {file_, line_, key});
    std::vector<std::string> items;
    for (const json& item : v) {
      if (!item.is_string()) ThrowBadInput("not a list of names", {file_, line_, key});
      items.push_back(item.get<std::string>());
    }
    return items;
  }
  std::vector<double> Reals(const char* key, std::size_t count) const {
    const json& v = Key(key);
    if (!v.is_array() || v.size() != count) {
      ThrowBadInput("one number per sensor expected (" + std::to_string(count) + ")",
                    {file_, line_, key});
    }
    std::vector<double> values;
    for (const json& item : v) {
      if (!item.is_number() || !std::isfinite(item.get<double>())) {
        ThrowBadInput("not a finite number", {file_, line_, key});
      }
      values.push_back(item.get<double>());
    }
    return values;
  }

 private:
  const json& object_;
  std::string file_;
  int line_;
};

}  // namespace

void WriteCaptureManifest(const std::filesystem::path& path,
                          const CaptureManifest& manifest) {
  const CaptureManifestHeader& h = manifest.header;
  std::string text =
      json{{"format", kManifestFormat},           {"format_version", kFormatVersion},
           {"steps", h.steps},            {"steps_per_rev", h.steps_per_rev},
           {"cameras", h.cameras},        {"sensors", h.sensors},
           {"device_serial", h.device_serial}, {"device_firmware", h.device_firmware},
           {"max_velocity", h.max_velocity}, {"accel", h.accel},
           {"fsr_samples", h.fsr_samples}}
          .dump() +
      "\n";
  for (const CaptureStepRecord& s : manifest.steps) {
    assert(s.force_n.size() == h.sensors.size() && s.raw.size() == h.sensors.size());
    json line = {{"step", s.step},
                 {"position", s.position},
                 {"rotation_rad", s.rotation_rad},
                 {"trigger", s.trigger},
                 {"device_t_ms", s.device_t_ms},
                 {"time", s.time},
                 {"retriggers", s.retriggers},
                 {"force_n", s.force_n},
                 {"raw", s.raw}};
    text += line.dump() + "\n";
  }
  WriteFileAtomic(path, text);
}

CaptureManifest ReadCaptureManifest(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::istringstream in(ReadWholeFile(path));
  CaptureManifest manifest;
  std::set<int> steps;
  int number = 0;
  bool header_read = false;
  for (std::string text; std::getline(in, text);) {
    ++number;
    if (text.empty()) continue;
    json object = json::parse(text, nullptr, false);
    if (object.is_discarded() || !object.is_object()) {
      ThrowBadInput("not a JSON object", {file, number});
    }
    const LineReader r(object, file, number);
    if (!header_read) {
      if (r.String("format") != kManifestFormat) ThrowBadInput("not a hoikit capture manifest", {file, number, "format"});
      if (r.Integer("format_version") != kFormatVersion) {
        ThrowBadInput("unsupported version (this hoikit reads 1)", {file, number, "format_version"});
      }
      CaptureManifestHeader& h = manifest.header;
      h.steps = r.Int("steps", 1, 100000);
      h.steps_per_rev = r.Int("steps_per_rev", 1, 100000000);
      h.cameras = r.Strings("cameras");
      h.sensors = r.Strings("sensors");
      h.device_serial = r.String("device_serial");
      h.device_firmware = r.String("device_firmware");
      h.max_velocity = r.Int("max_velocity", 1, 500);
      h.accel = r.Int("accel", 1, 5000);
      h.fsr_samples = r.Int("fsr_samples", 1, 1000);
      header_read = true;
      continue;
    }
    CaptureStepRecord s;
    s.step = r.Int("step", 0, manifest.header.steps - 1);
    if (!steps.insert(s.step).second) {
      ThrowBadInput("step " + std::to_string(s.step) + " listed twice", {file, number, "step"});
    }
    s.position = r.Integer("position");
    s.rotation_rad = r.Real("rotation_rad");
    s.trigger = r.Unsigned32("trigger");
    s.device_t_ms = r.Unsigned32("device_t_ms");
    s.time = r.String("time");
    s.retriggers = r.Int("retriggers", 0, 1000);
    s.force_n = r.Reals("force_n", manifest.header.sensors.size());
    s.raw = r.Reals("raw", manifest.header.sensors.size());
    manifest.steps.push_back(std::move(s));
  }
  if (!header_read) ThrowBadInput("empty capture manifest", {file});
  return manifest;
}

}  // namespace hoikit
