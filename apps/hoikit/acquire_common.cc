#include "acquire_common.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "hoikit/core/logging.h"
#include "hoikit/io/session/session.h"
#include "option_checks.h"

namespace hoikit::cli {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void OnInterrupt(int) {
  if (g_interrupted.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
  static const char kMessage[] =
      "\nhoikit acquire: stopping after this step (Ctrl-C again to quit at once)\n";
  [[maybe_unused]] const auto n = write(2, kMessage, sizeof(kMessage) - 1);
}

}  // namespace

void AddAcquireOptions(CLI::App& app, AcquireArgs* a) {
  app.add_option("--port", a->port,
                 "Serial port of the box, e.g. /dev/ttyUSB0 or the path hoikit device-sim "
                 "prints (a symbolic link is followed anew on reconnection); `auto` tries "
                 "every serial port and keeps the one that answers HELLO")
      ->capture_default_str();
  app.add_option("--timeout-ms", a->timeout_ms, "Wait for a reply per attempt, milliseconds")
      ->check(Between(1, 60000))
      ->capture_default_str();
  app.add_option("--retries", a->retries,
                 "Re-sends of a request (same sequence number) before the box counts as "
                 "disconnected")
      ->check(Between(0, 100))
      ->capture_default_str();
  app.add_option("--reconnect-s", a->reconnect_s,
                 "After a disconnection, keep reopening the port for this long, seconds")
      ->check(Between(0.0, 3600.0))
      ->capture_default_str();
  app.add_option("--cameras", a->cameras,
                 "Camera sources: `sim` (the simulator's virtual cameras: the box world at "
                 "the gripper's angle, with ground truth), `folder:DIR` (replay a session "
                 "folder, or DIR/<camera>/ image folders with --template), or "
                 "`v4l2:0,1,2,3` (VideoCapture devices by index or path; NAME=DEV names "
                 "one; needs --template)")
      ->capture_default_str();
  app.add_option("--template", a->template_dir,
                 "A session folder whose session.yaml and markers/ describe the box "
                 "(board, markers, fingertips, camera names), for v4l2 cameras; default: none");
  app.add_option("--width", a->width,
                 "Image width, pixels (sim: default 1920; v4l2: default the template's)")
      ->check(Between(0, 8192));
  app.add_option("--height", a->height,
                 "Image height, pixels (sim: default 1080; v4l2: default the template's)")
      ->check(Between(0, 8192));
  app.add_option("--exposure-ms", a->exposure_ms,
                 "v4l2 exposure time, milliseconds; 0 keeps auto exposure")
      ->check(Between(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--camera-fps", a->camera_fps, "v4l2 frame rate; 0 keeps the default")
      ->check(Between(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--sim-seed", a->sim_seed,
                 "Seed of the virtual cameras' box world (as hoikit simulate box --seed; "
                 "give hoikit device-sim the same --seed for matching forces)")
      ->capture_default_str();
  app.add_option("--sim-noise-px", a->sim_noise,
                 "Virtual cameras' sensor noise, standard deviation in 8-bit grey levels")
      ->check(Between(0.0, 50.0))
      ->capture_default_str();
  app.add_option("--camera-drop-rate", a->camera_drop_rate,
                 "Fault injection: each camera drops this fraction of its frames (0-1), "
                 "which are retriggered")
      ->check(Between(0.0, 0.99))
      ->capture_default_str();
  app.add_option("--max-retriggers", a->max_retriggers,
                 "Triggers fired again for a camera that dropped its frame, per capture")
      ->check(Between(0, 100))
      ->capture_default_str();
  app.add_option("--png-compression", a->png_compression, "PNG zlib level of the images written, 0-9 (0: none, fastest; 9: smallest, slowest)")
      ->check(Between(0, 9))
      ->capture_default_str();
  app.add_flag("--json", a->json, "Print the summary as JSON on stdout");
}

std::unique_ptr<DeviceClient> ConnectBox(const AcquireArgs& args) {
  DeviceClientOptions options;
  options.timeout_s = args.timeout_ms / 1000.0;
  options.retries = args.retries;
  options.reconnect_s = args.reconnect_s;
  std::unique_ptr<DeviceClient> device = ConnectDevice(args.port, options);
  if (!IsQuiet()) {
    const DeviceIdentity& id = device->identity();
    std::fprintf(stderr, "connected to box %s on %s (firmware %s, %d steps per revolution)\n",
                 id.serial.c_str(), device->port_name().c_str(), id.firmware.c_str(),
                 id.steps_per_rev);
  }
  return device;
}

CameraSetup OpenCameras(const AcquireArgs& args, int steps, int calib_views) {
  CameraSetupOptions options;
  options.spec = args.cameras;
  options.sim.world.seed = args.sim_seed;
  options.sim.world.steps = steps;
  if (args.width > 0) options.sim.world.lens.width = args.width;
  if (args.height > 0) options.sim.world.lens.height = args.height;
  options.sim.calib.views = std::max(1, calib_views);
  options.sim.render.noise_sigma = args.sim_noise;
  options.sim.png_compression = args.png_compression;
  options.v4l2.width = args.width;
  options.v4l2.height = args.height;
  options.v4l2.exposure_s = args.exposure_ms / 1000.0;
  options.v4l2.fps = args.camera_fps;
  options.template_dir = args.template_dir;
  options.drop_rate = args.camera_drop_rate;
  return MakeCameras(options);
}

int SessionSteps(const std::string& session, int fallback) {
  const SessionLayout layout(session);
  std::error_code ec;
  if (!std::filesystem::exists(layout.SessionYaml(), ec)) return fallback;
  const int steps = ReadSessionSpec(layout.SessionYaml()).num_steps;
  return steps > 0 ? steps : fallback;
}

void InstallInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

void RestoreInterruptHandler() { std::signal(SIGINT, SIG_DFL); }

bool InterruptRequested() { return g_interrupted; }
void ClearInterrupt() { g_interrupted = false; }

}  // namespace hoikit::cli
