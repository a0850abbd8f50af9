#include "hoikit/device/device_sim.h"

#include <poll.h>

#include <algorithm>
#include <cstdio>

#include "hoikit/core/check.h"
#include "hoikit/core/logging.h"
#include "hoikit/device/device_grasp.h"
#include "hoikit/device/device_pty.h"
#include "hoikit/device/device_sim_hardware.h"

namespace hoikit {
namespace {

// The longest sleep between two looks at `stop` and the terminal, microseconds.
constexpr std::uint64_t kMaxWaitUs = 20000;

// The simulator's identity: "SIM-" and the seed, so two simulators differ.
std::string SerialNumber(std::uint64_t seed) {
  char text[32];
  std::snprintf(text, sizeof(text), "SIM-%08llX", static_cast<unsigned long long>(seed));
  return text;
}

// Sleeps until the terminal has input or `wait_us` passed.
void WaitForInput(const PseudoTerminal& pty, std::uint64_t wait_us) {
  pollfd fd{pty.fd(), POLLIN, 0};
  const timespec timeout{static_cast<time_t>(wait_us / 1000000),
                         static_cast<long>(wait_us % 1000000) * 1000};
  ppoll(&fd, 1, &timeout, nullptr);
}

// The box world the sensors feel. Its lens shapes only the cameras, which the
// device has none of; a small one keeps the start quick (with it, 0.2 s pass from
// the program's libraries being loaded to the terminal being open).
BoxWorld MakeForceWorld(BoxWorldOptions options) {
  options.lens.width = 160;
  options.lens.height = 120;
  return MakeBoxWorld(options);
}

// Runs the simulator's loop: the state that lives as long as one run.
class DeviceSimulator {
 public:
  explicit DeviceSimulator(const DeviceSimOptions& options)
      : options_(options),
        world_(MakeForceWorld(options.world)),
        link_(options.faults, options.world.seed),
        hardware_(world_, HardwareOptions(options), &link_, options.world.seed),
        serial_(SerialNumber(options.world.seed)),
        device_(&hardware_, DeviceConfig(options, serial_)) {}

  DeviceSimSummary Run(const std::atomic<bool>& stop,
                       const std::function<void(const std::string&)>& on_port);

 private:
  static SimHardwareOptions HardwareOptions(const DeviceSimOptions& options) {
    SimHardwareOptions hardware;
    hardware.steps_per_rev = options.steps_per_rev;
    hardware.start_position = options.start_position;
    return hardware;
  }
  static firmware::DeviceConfig DeviceConfig(const DeviceSimOptions& options,
                                             const std::string& serial) {
    firmware::DeviceConfig config;
    config.serial = serial.c_str();
    config.steps_per_rev = options.steps_per_rev;
    const auto calibration = SimulatedFsrCalibrations();
    for (int i = 0; i < firmware::kSensors; ++i) {
      config.sensor_names[i] = kFingerNames[i].c_str();
      config.calibration[i] = calibration[i];
    }
    return config;
  }

  void OpenPort(const std::function<void(const std::string&)>& on_port);
  // Feeds the bytes read to the device one by one, watching for the injected
  // faults' moments; false when the port was closed (the rest is lost with it).
  bool Feed(const char* bytes, std::size_t size,
            const std::function<void(const std::string&)>& on_port);
  void NoteTriggers();

  DeviceSimOptions options_;
  BoxWorld world_;
  DeviceLink link_;
  SimHardware hardware_;
  std::string serial_;  // the device's config points into it
  firmware::Device device_;
  PseudoTerminal pty_;
  DeviceSimSummary summary_;
  bool disconnected_ = false;
  bool stall_armed_ = false;
};

void DeviceSimulator::OpenPort(const std::function<void(const std::string&)>& on_port) {
  // The link moves to the new terminal before the old one hangs up: a host reopening
  // the link never resolves a closed terminal's path, which the kernel may already have
  // given to another process.
  PseudoTerminal next = PseudoTerminal::Open();
  if (!options_.link.empty()) PointLinkAt(options_.link, next.path());
  pty_ = std::move(next);
  summary_.ports.push_back(pty_.path());
  spdlog::info("device-sim: serving on {}{}", pty_.path(),
               options_.link.empty() ? "" : " (" + options_.link + ")");
  if (on_port) on_port(pty_.path());
}

void DeviceSimulator::NoteTriggers() {
  while (summary_.triggers.size() < device_.trigger_count()) {
    DeviceTrigger trigger;
    trigger.index = static_cast<std::uint32_t>(summary_.triggers.size() + 1);
    trigger.t_ms = hardware_.Millis();
    trigger.device_position = device_.position();
    trigger.angle_rad = hardware_.angle_rad();
    trigger.world_step = NearestWorldStep(world_, trigger.angle_rad);
    spdlog::debug("device-sim: trigger {} at position {} ({:.3f} rad)", trigger.index,
                  trigger.device_position, trigger.angle_rad);
    summary_.triggers.push_back(trigger);
  }
}

bool DeviceSimulator::Feed(const char* bytes, std::size_t size,
                           const std::function<void(const std::string&)>& on_port) {
  for (std::size_t i = 0; i < size; ++i) {
    device_.Receive(bytes + i, 1);
    const firmware::DeviceCounters& counters = device_.counters();
    NoteTriggers();
    if (!stall_armed_ && options_.stall_at_rotation > 0 &&
        counters.rotations >= static_cast<std::uint32_t>(options_.stall_at_rotation)) {
      stall_armed_ = true;
      const std::int64_t steps =
          std::abs(static_cast<std::int64_t>(device_.rest_position()) - device_.position());
      hardware_.ArmStall(steps / 2);
      spdlog::info("device-sim: ROT {} will stall after {} steps", counters.rotations,
                   steps / 2);
    }
    const std::uint64_t answered = counters.requests + counters.replays;
    if (!disconnected_ && options_.disconnect_after > 0 &&
        answered >= static_cast<std::uint64_t>(options_.disconnect_after)) {
      disconnected_ = true;
      ++summary_.disconnects;
      link_.DiscardQueued();  // the reply to request N never leaves
      spdlog::info("device-sim: disconnecting after request {}", answered);
      OpenPort(on_port);  // hangs up the current terminal
      return false;
    }
  }
  return true;
}

DeviceSimSummary DeviceSimulator::Run(
    const std::atomic<bool>& stop, const std::function<void(const std::string&)>& on_port) {
  const std::uint64_t start_us = hardware_.NowMicros();
  device_.Begin();
  OpenPort(on_port);
  char buffer[512];
  while (!stop.load()) {
    const std::uint64_t now = hardware_.NowMicros();
    const std::uint64_t wait = std::min<std::uint64_t>(
        device_.MicrosUntilNextEvent(kMaxWaitUs), link_.MicrosUntilDue(now, kMaxWaitUs));
    if (wait > 0) WaitForInput(pty_, wait);
    for (;;) {
      const std::size_t n = pty_.Read(buffer, sizeof(buffer));
      if (n == 0 || !Feed(buffer, n, on_port)) break;
    }
    device_.Poll();
    link_.Flush(hardware_.NowMicros(), &pty_);
  }
  if (!options_.link.empty()) RemoveLinkIfAt(options_.link, pty_.path());
  pty_.Close();
  summary_.device = device_.counters();
  summary_.link = link_.counters();
  summary_.stalls = hardware_.stalls();
  summary_.final_position = device_.position();
  summary_.homed = device_.homed();
  summary_.faults = device_.faults();
  summary_.run_s = static_cast<double>(hardware_.NowMicros() - start_us) * 1e-6;
  return summary_;
}

}  // namespace

void DeviceSimOptions::Check() const {
  world.Check();
  HOIKIT_CHECK_OPTION(DeviceSimOptions, steps_per_rev,
                      steps_per_rev >= 200 && steps_per_rev <= 1000000);
  HOIKIT_CHECK_OPTION(DeviceSimOptions, start_position,
                      start_position > -1000000000 && start_position < 1000000000);
  HOIKIT_CHECK_OPTION(DeviceSimOptions, disconnect_after, disconnect_after >= 0);
  HOIKIT_CHECK_OPTION(DeviceSimOptions, stall_at_rotation, stall_at_rotation >= 0);
  faults.Check();
}

DeviceSimSummary RunDeviceSim(const DeviceSimOptions& options,
                              const std::atomic<bool>& stop,
                              const std::function<void(const std::string&)>& on_port) {
  options.Check();
  DeviceSimulator simulator(options);
  return simulator.Run(stop, on_port);
}

}  // namespace hoikit
