// hoikit device-sim: the acquisition box's firmware core on simulated hardware,
// answering docs/protocol.md on a pseudo-terminal (device/device_sim.h). Prints the
// terminal's path on stdout first (and again after each injected disconnect), runs
// until SIGINT or SIGTERM, then prints its summary.
#include <cstdio>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "stop_signal.h"
#include "hoikit/device/device_sim.h"
#include "hoikit/report/device_sim_report.h"

namespace hoikit::cli {
namespace {

}  // namespace

int RunDeviceSim(int argc, char** argv) {
  CLI::App app(
      "Simulate the acquisition box (seed 004 §4): the firmware core answers the device "
      "protocol (docs/protocol.md) on a pseudo-terminal in real time; its force sensors "
      "feel the box world's grasp at the gripper's angle. Prints the terminal's path "
      "first; stops on Ctrl-C or SIGTERM and prints a summary",
      "hoikit device-sim");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  DeviceSimOptions options;
  bool json = false;
  app.add_option("--link", options.link,
                 "Keep a symbolic link with this name at the terminal (moved after a "
                 "disconnect, removed at the end); default: none");
  app.add_option("--seed", options.world.seed,
                 "Seed of the box world (as `hoikit simulate box --seed`), the sensor "
                 "noise and the injected faults")
      ->capture_default_str();
  app.add_option("--world-steps", options.world.steps,
                 "Rotation steps of the box world over 360 degrees (as `hoikit simulate "
                 "box --steps`): the grasp of the nearest step is felt")
      ->check(Between(1, 3600))
      ->capture_default_str();
  app.add_option("--steps-per-rev", options.steps_per_rev,
                 "Motor steps per gripper revolution (after microstepping and gearing)")
      ->check(Between(200, 1000000))
      ->capture_default_str();
  app.add_option("--start-position", options.start_position,
                 "Gripper position at power-on, motor steps from home (HOME finds it)")
      ->capture_default_str();
  app.add_option("--noise-n", options.world.forces.noise_n,
                 "Force sensor noise, standard deviation, newtons")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--garble-rate", options.faults.garble_rate,
                 "Probability that a reply has one byte changed (0-1)")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--drop-rate", options.faults.drop_rate,
                 "Probability that a reply is not sent (0-1)")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--latency-ms", options.faults.latency_ms,
                 "Delay of every line from the device, milliseconds")
      ->check(Between(0, 10000))
      ->capture_default_str();
  app.add_option("--disconnect-after", options.disconnect_after,
                 "Execute the N-th request without answering, hang up and open a new "
                 "terminal (its path printed, --link moved); once; 0 = never")
      ->check(AtLeast(0))
      ->capture_default_str();
  app.add_option("--stall", options.stall_at_rotation,
                 "The K-th ROT stalls half-way (fault 01 until HOME); once; 0 = never")
      ->check(AtLeast(0))
      ->capture_default_str();
  app.add_flag("--json", json, "Print the summary at the end as JSON");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const DeviceSimSummary summary =
        hoikit::RunDeviceSim(options, StopOnInterrupt(), [](const std::string& port) {
          std::printf("%s\n", port.c_str());
          std::fflush(stdout);
        });
    if (json) {
      std::printf("%s\n", DeviceSimJson(summary).dump(2).c_str());
    } else {
      PrintDeviceSim(summary, stdout);
    }
    return 0;
  });
}

}  // namespace hoikit::cli
