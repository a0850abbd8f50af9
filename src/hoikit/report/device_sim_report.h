// What `hoikit device-sim` prints when it stops: the JSON summary and its text form
// (requests served, faults injected and how the host's retries went, triggers with
// the gripper's angle).
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/device/device_sim.h"

namespace hoikit {

// {"ports": [...], "run_s", "requests", "replays", "frame_errors", "lines",
//  "rotations", "homings", "replies", "garbled", "dropped", "lost", "disconnects",
//  "stalls", "final_position_steps", "homed", "faults", "triggers": [{"index",
//  "t_ms", "position_steps", "angle_deg", "world_step"}]}.
nlohmann::json DeviceSimJson(const DeviceSimSummary& summary);

// A few lines: ports, requests and replays, injected faults, the final state, one
// line per trigger.
void PrintDeviceSim(const DeviceSimSummary& summary, FILE* out);

}  // namespace hoikit
