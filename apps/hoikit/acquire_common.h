// What the `hoikit acquire` actions share (acquire.cc, acquire_menu.cc): the options
// of the connection and the cameras, connecting to the box, opening the cameras for
// an acquisition of a number of steps and views, and Ctrl-C.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "hoikit/acquire/device_client.h"
#include "hoikit/pipeline/acquire_setup.h"

namespace CLI {
class App;
}

namespace hoikit::cli {

struct AcquireArgs {
  std::string port = "auto";
  int timeout_ms = 250;
  int retries = 5;
  double reconnect_s = 10.0;
  std::string cameras = "sim";
  std::string template_dir;
  int width = 0;   // pixels; 0: 1920 for sim, the template's for v4l2
  int height = 0;
  double exposure_ms = 0;  // v4l2; 0 = auto
  double camera_fps = 0;   // v4l2; 0 = the driver's default
  std::uint64_t sim_seed = 1;
  double sim_noise = 2.0;  // grey levels
  double camera_drop_rate = 0;
  int max_retriggers = 3;
  int png_compression = 1;
  bool json = false;
};

// Adds the connection and camera options to the `hoikit acquire` group.
void AddAcquireOptions(CLI::App& app, AcquireArgs* args);

// Connects to the box (`--port`, auto-detection) and says on stderr where it is.
std::unique_ptr<DeviceClient> ConnectBox(const AcquireArgs& args);

// The cameras of `--cameras`, for an acquisition of `steps` steps and `calib_views`
// calibration views (the virtual cameras' world is built for them).
CameraSetup OpenCameras(const AcquireArgs& args, int steps, int calib_views);

// The steps of the acquisition in `session` (its session.yaml), or `fallback` when it
// has none: the virtual cameras' world of a calibration capture must be that of the
// session's acquisition, whose ground truth it rewrites.
int SessionSteps(const std::string& session, int fallback);

// Ctrl-C: the first asks the running acquisition to stop after its current step (the
// session stays resumable); a second one ends the program at once.
void InstallInterruptHandler();
void RestoreInterruptHandler();  // Ctrl-C ends the program again
bool InterruptRequested();
void ClearInterrupt();

}  // namespace hoikit::cli
