// `hoikit device-sim`: the acquisition box's firmware core (firmware/) running in
// real time on simulated hardware (device_sim_hardware.h), answering docs/protocol.md
// on a pseudo-terminal (device_pty.h) through a link with injected faults
// (device_link.h). The force sensors feel the box world's grasp at the gripper's
// true angle, so an acquisition against the simulator can be checked against the
// world's ground truth (`hoikit simulate box` with the same --seed and --steps).
//
// Fault injection (docs/firmware.md):
//   garble / drop / latency   per reply, from the seeded link (device_link.h);
//   disconnect_after N        the N-th request (counted over the whole run) is
//                             executed but not answered: the terminal hangs up at
//                             once and a new one opens (its path reported again,
//                             --link moved to it); once per run;
//   stall_at_rotation K       the K-th ROT of the run turns half its steps, then the
//                             motor stalls: the driver reports it, the motion ends
//                             (EVT DONE where it stopped), STATUS shows fault 01
//                             and ROT gets ERR 6 until HOME; once per run.
//
// Timing: the simulator sleeps until the core's next step (ppoll with the core's
// MicrosUntilNextEvent()), so pulses are late by the host's wake-up latency only
// (measured in device_sim_test: motion durations within a few ms of the plan).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hoikit/device/device_link.h"
#include "hoikit/sim/box_world.h"
#include "hoikit_firmware.h"

namespace hoikit {

struct DeviceSimOptions {
  // The box world whose grasp the sensors feel: its seed (also the seed of the
  // sensor noise and of the link's faults), its rotation steps (the contacts of the
  // nearest step are used), and its forces' noise. Its lens is not used.
  BoxWorldOptions world;
  std::int32_t steps_per_rev = 3200;  // motor steps per gripper revolution
  std::int64_t start_position = 400;  // gripper at power-on, steps from home
  std::string link;                   // a symbolic link kept at the terminal; "" none
  LinkFaultOptions faults;
  int disconnect_after = 0;   // requests; 0: never
  int stall_at_rotation = 0;  // 1-based ROT count; 0: never

  void Check() const;
};

// One TRIG as the simulator saw it: where the gripper was when the line rose.
struct DeviceTrigger {
  std::uint32_t index = 0;          // the device's trigger count, from 1
  std::uint32_t t_ms = 0;           // device clock
  std::int32_t device_position = 0;  // steps, as STATUS reports it
  double angle_rad = 0.0;            // true angle about the pronation axis, [0, 2 pi)
  int world_step = 0;                // the box world's step nearest to it
};

struct DeviceSimSummary {
  std::vector<std::string> ports;     // every terminal opened, in order
  firmware::DeviceCounters device;    // lines, requests, replays, frame errors, motions
  SimulatedLinkCounters link;                  // replies garbled, dropped; lines lost
  int disconnects = 0;
  std::uint64_t stalls = 0;
  std::vector<DeviceTrigger> triggers;
  std::int32_t final_position = 0;  // steps
  bool homed = false;
  std::uint8_t faults = 0;
  double run_s = 0.0;  // wall time, seconds
};

// Runs until `stop` is set (checked every 20 ms at most). `on_port` is called with
// the terminal's path when it opens and again after each disconnect, once the link
// (if any) points at it. Throws Error(kIo) when no pseudo-terminal can be
// opened, Error(kUsage) for bad options.
DeviceSimSummary RunDeviceSim(const DeviceSimOptions& options,
                              const std::atomic<bool>& stop,
                              const std::function<void(const std::string&)>& on_port);

}  // namespace hoikit
