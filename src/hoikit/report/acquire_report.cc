#include "hoikit/report/acquire_report.h"

#include <fmt/format.h>

#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {

nlohmann::json LinkJson(const LinkCounters& link) {
  return {{"requests", link.requests},     {"retries", link.retries},
          {"timeouts", link.timeouts},     {"garbled", link.garbled},
          {"device_errors", link.device_errors}, {"reconnects", link.reconnects}};
}

void Print(const nlohmann::json& json, FILE* out) {
  std::fprintf(out, "%s\n", json.dump(2).c_str());
}

std::string Forces(const std::vector<std::string>& sensors, const std::vector<double>& force_n) {
  std::string text;
  for (std::size_t i = 0; i < force_n.size() && i < sensors.size(); ++i) {
    text += fmt::format("{}{} {:.3f} N", i ? ", " : "", sensors[i], force_n[i]);
  }
  return text;
}

}  // namespace

std::string FormatAcquireProgress(const AcquireProgress& p) {
  using Event = AcquireProgress::Event;
  switch (p.event) {
    case Event::kHoming:
      return "homing the gripper";
    case Event::kMoving:
      return fmt::format("step {}/{}: rotating to {:.1f} deg", p.step + 1, p.steps, p.angle_deg);
    case Event::kStepDone:
      return fmt::format("step {}/{}: {:.1f} deg, forces {}{} ({:.2f} s)", p.step + 1, p.steps,
                         p.angle_deg, Forces(p.sensors, p.force_n),
                         p.retriggers ? fmt::format(", {} retriggers", p.retriggers) : "",
                         p.step_seconds);
    case Event::kStepRepeated:
      return fmt::format("step {}/{}: {}", p.step + 1, p.steps, p.note);
    case Event::kReturningHome:
      return "returning home";
  }
  return {};
}

nlohmann::json AcquireJson(const AcquireSummary& s) {
  nlohmann::json json = {{"session", s.session},
                         {"steps", s.steps},
                         {"steps_captured", s.steps_captured},
                         {"steps_resumed", s.steps_resumed},
                         {"complete", s.complete},
                         {"interrupted", s.interrupted},
                         {"retriggers", s.retriggers},
                         {"dropped_frames", s.dropped_frames},
                         {"steps_repeated", s.steps_repeated},
                         {"motion",
                          {{"motions", s.motion.motions},
                           {"homings", s.motion.homings},
                           {"recoveries", s.motion.recoveries},
                           {"stalls", s.motion.stalls}}},
                         {"seconds", s.seconds}};
  json.update(LinkJson(s.link));
  const double n = std::max(1, s.steps_captured);
  json["seconds_per_step"] = {{"motion", s.motion.seconds / n},
                              {"capture", s.seconds_capture / n},
                              {"forces", s.seconds_forces / n},
                              {"write", s.seconds_write / n}};
  return json;
}

void PrintAcquireReport(const AcquireSummary& s, bool json, FILE* out) {
  if (json) return Print(AcquireJson(s), out);
  std::fprintf(out, "acquired %s: %d/%d steps (%d this run, %d resumed)%s\n", s.session.c_str(),
               s.steps_captured + s.steps_resumed, s.steps, s.steps_captured, s.steps_resumed,
               s.interrupted ? ", interrupted: continue with --resume" : "");
  std::fprintf(out, "  link     %d requests, %d retries, %d timeouts, %d garbled lines, "
               "%d device errors, %d reconnects\n",
               s.link.requests, s.link.retries, s.link.timeouts, s.link.garbled,
               s.link.device_errors, s.link.reconnects);
  std::fprintf(out, "  cameras  %d retriggers for %d dropped frames\n", s.retriggers,
               s.dropped_frames);
  std::fprintf(out, "  motion   %d motions, %d homings, %d recoveries, %d stalls, %d steps "
               "repeated\n",
               s.motion.motions, s.motion.homings, s.motion.recoveries, s.motion.stalls,
               s.steps_repeated);
  const double n = std::max(1, s.steps_captured);
  std::fprintf(out, "  per step motion %.3f s, capture %.3f s, forces %.3f s, write %.3f s\n",
               s.motion.seconds / n, s.seconds_capture / n, s.seconds_forces / n,
               s.seconds_write / n);
  std::fprintf(out, "acquire: %.2f s\n", s.seconds);
}

nlohmann::json CalibCaptureJson(const CalibCaptureSummary& s) {
  return {{"session", s.session},         {"views", s.views},
          {"images", s.images},           {"retriggers", s.retriggers},
          {"dropped_frames", s.dropped_frames}, {"seconds", s.seconds}};
}

void PrintCalibCaptureReport(const CalibCaptureSummary& s, bool json, FILE* out) {
  if (json) return Print(CalibCaptureJson(s), out);
  std::fprintf(out, "%s\n", s.BriefReport().c_str());
}

nlohmann::json SnapshotJson(const SnapshotSummary& s) {
  return {{"folder", s.folder.string()}, {"images", s.images}, {"retriggers", s.retriggers},
          {"position", s.position},      {"angle_deg", s.angle_deg}};
}

void PrintSnapshotReport(const SnapshotSummary& s, bool json, FILE* out) {
  if (json) return Print(SnapshotJson(s), out);
  std::fprintf(out, "snapshot %s: %d images at %.1f deg\n", s.folder.string().c_str(),
               s.images, s.angle_deg);
}

nlohmann::json VideoJson(const VideoSummary& s) {
  return {{"folder", s.folder.string()},  {"triggers", s.triggers},
          {"frames", s.frames},           {"dropped_frames", s.dropped_frames},
          {"late_triggers", s.late_triggers}, {"seconds", s.seconds},
          {"fps", s.achieved_fps},        {"error", s.error}};
}

void PrintVideoReport(const VideoSummary& s, bool json, FILE* out) {
  if (json) return Print(VideoJson(s), out);
  std::fprintf(out, "video %s: %d triggers, %d frames (%d dropped), %.1f s at %.1f fps%s%s\n",
               s.folder.string().c_str(), s.triggers, s.frames, s.dropped_frames, s.seconds,
               s.achieved_fps, s.error.empty() ? "" : "; stopped: ", s.error.c_str());
}

void PrintForceSamples(const std::vector<std::string>& sensors,
                       const std::vector<FsrReading>& samples, FILE* out) {
  std::string header = "t_ms";
  for (const std::string& s : sensors) header += "," + s + "_raw";
  for (const std::string& s : sensors) header += "," + s + "_n";
  std::fprintf(out, "%s\n", header.c_str());
  for (const FsrReading& r : samples) {
    std::string line = std::to_string(r.t_ms);
    for (const int raw : r.raw) line += "," + std::to_string(raw);
    for (const double n : r.force_n) line += fmt::format(",{:.4f}", n);
    std::fprintf(out, "%s\n", line.c_str());
  }
}

nlohmann::json DeviceJson(const DeviceState& r) {
  return {{"port", r.port},
          {"protocol", r.identity.protocol},
          {"firmware", r.identity.firmware},
          {"serial", r.identity.serial},
          {"steps_per_rev", r.identity.steps_per_rev},
          {"panels", r.identity.panels},
          {"sensors", r.identity.sensors},
          {"position", r.status.position},
          {"angle_deg", 360.0 * static_cast<double>(r.status.position) /
                            std::max(1, r.identity.steps_per_rev)},
          {"moving", r.status.moving},
          {"homed", r.status.homed},
          {"faults", r.status.faults},
          {"fault_names", FaultNames(r.status.faults)},
          {"device_t_ms", r.status.t_ms},
          {"fsr_raw", r.forces.raw},
          {"fsr_n", r.forces.force_n},
          {"link", LinkJson(r.link)}};
}

void PrintDeviceReport(const DeviceState& r, bool json, FILE* out) {
  if (json) return Print(DeviceJson(r), out);
  const DeviceIdentity& id = r.identity;
  std::fprintf(out, "box %s on %s: firmware %s, protocol %d, %d steps per revolution\n",
               id.serial.c_str(), r.port.c_str(), id.firmware.c_str(), id.protocol,
               id.steps_per_rev);
  std::fprintf(out, "  panels   %s\n", JoinShortened(id.panels).c_str());
  std::fprintf(out, "  gripper  position %lld steps (%.1f deg), %s, %s, faults: %s\n",
               static_cast<long long>(r.status.position),
               360.0 * static_cast<double>(r.status.position) / std::max(1, id.steps_per_rev),
               r.status.moving ? "moving" : "standing", r.status.homed ? "homed" : "not homed",
               FaultNames(r.status.faults).c_str());
  std::fprintf(out, "  forces   %s\n", Forces(id.sensors, r.forces.force_n).c_str());
  std::string raw;
  for (std::size_t i = 0; i < r.forces.raw.size(); ++i) {
    raw += fmt::format("{}{} {}", i ? ", " : "", i < id.sensors.size() ? id.sensors[i] : "?",
                       r.forces.raw[i]);
  }
  std::fprintf(out, "  raw ADC  %s\n", raw.c_str());
}

}  // namespace hoikit
