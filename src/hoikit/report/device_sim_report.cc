#include "hoikit/report/device_sim_report.h"

#include <numbers>

#include "hoikit/report/report_values.h"

namespace hoikit {

nlohmann::json DeviceSimJson(const DeviceSimSummary& summary) {
  using nlohmann::json;
  json triggers = json::array();
  for (const DeviceTrigger& t : summary.triggers) {
    triggers.push_back({{"index", t.index},
                        {"t_ms", t.t_ms},
                        {"position_steps", t.device_position},
                        {"angle_deg", t.angle_rad * 180 / std::numbers::pi},
                        {"world_step", t.world_step}});
  }
  const firmware::DeviceCounters& d = summary.device;
  const SimulatedLinkCounters& l = summary.link;
  return {{"ports", summary.ports},
          {"run_s", summary.run_s},
          {"lines", d.lines},
          {"requests", d.requests},
          {"replays", d.replays},
          {"frame_errors", d.frame_errors},
          {"rotations", d.rotations},
          {"homings", d.homings},
          {"replies", l.replies},
          {"garbled", l.garbled},
          {"dropped", l.dropped},
          {"lost", l.lost},
          {"disconnects", summary.disconnects},
          {"stalls", summary.stalls},
          {"final_position_steps", summary.final_position},
          {"homed", summary.homed},
          {"faults", summary.faults},
          {"triggers", std::move(triggers)}};
}

void PrintDeviceSim(const DeviceSimSummary& summary, FILE* out) {
  const firmware::DeviceCounters& d = summary.device;
  const SimulatedLinkCounters& l = summary.link;
  std::fprintf(out, "device-sim: %.1f s on %s\n", summary.run_s,
               JoinShortened(summary.ports).c_str());
  std::fprintf(out,
               "%u requests executed, %u replayed (same SEQ), %u framing errors, "
               "%u lines in all\n",
               d.requests, d.replays, d.frame_errors, d.lines);
  std::fprintf(out, "%u rotations, %u homings, %llu stalls injected\n", d.rotations,
               d.homings, static_cast<unsigned long long>(summary.stalls));
  std::fprintf(out,
               "link: %llu replies, %llu garbled, %llu dropped, %llu lines lost; "
               "%d disconnects\n",
               static_cast<unsigned long long>(l.replies),
               static_cast<unsigned long long>(l.garbled),
               static_cast<unsigned long long>(l.dropped),
               static_cast<unsigned long long>(l.lost), summary.disconnects);
  std::fprintf(out, "final position %d steps, %s, faults %02X\n", summary.final_position,
               summary.homed ? "homed" : "not homed", summary.faults);
  if (summary.triggers.empty()) return;
  std::fprintf(out, "%7s %10s %14s %10s %10s\n", "trigger", "t_ms", "position_steps",
               "angle_deg", "world_step");
  for (const DeviceTrigger& t : summary.triggers) {
    std::fprintf(out, "%7u %10u %14d %10.3f %10d\n", t.index, t.t_ms, t.device_position,
                 t.angle_rad * 180 / std::numbers::pi, t.world_step);
  }
}

}  // namespace hoikit
