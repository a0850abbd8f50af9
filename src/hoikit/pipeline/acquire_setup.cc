#include "hoikit/pipeline/acquire_setup.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hoikit/acquire/dropped_frames.h"
#include "hoikit/acquire/folder_camera.h"
#include "hoikit/acquire/serial_transport.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

TransportOpener Opener(const std::string& port) {
  return [port] { return OpenSerialPort(port); };
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

SessionSpec ReadTemplate(const fs::path& dir, const std::string& why) {
  if (dir.empty()) {
    ThrowUsage(why + " needs --template DIR: a session folder whose session.yaml and "
                     "markers/ describe the box (board, markers, fingertips)");
  }
  return ReadSessionSpec(SessionLayout(dir).SessionYaml());
}

// A replay of a session folder: capture images by step, calibration images by view.
CameraSetup ReplaySession(const fs::path& dir) {
  const SessionLayout layout(dir);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  CameraSetup setup;
  for (const std::string& name : spec.cameras) {
    const std::vector<fs::path> calib = layout.ListCalibImages(name);
    const int steps = spec.num_steps;
    setup.cameras.push_back(MakeFolderCamera(
        name, fmt::format("replay of {}", dir.string()),
        [layout, name, calib, steps](const FrameRequest& r) -> fs::path {
          if (r.kind == FrameKind::kCalibration) {
            return r.index < static_cast<int>(calib.size()) ? calib[r.index] : fs::path();
          }
          int step = r.index;
          if (r.kind != FrameKind::kCapture && r.steps_per_rev > 0 && steps > 0) {
            step = static_cast<int>(std::llround(static_cast<double>(r.position) * steps /
                                                 r.steps_per_rev)) % steps;
          }
          return layout.CaptureImage(step, name);
        }));
  }
  std::error_code ec;
  setup.files = CopySessionFiles(dir, fs::exists(layout.GroundTruth().dir, ec));
  setup.replay_steps = spec.num_steps;
  return setup;
}

CameraSetup ImageFolders(const fs::path& dir, const fs::path& template_dir) {
  CameraSetup setup;
  const SessionSpec spec = ReadTemplate(template_dir, "a folder of images per camera");
  for (const std::string& name : spec.cameras) {
    setup.cameras.push_back(MakeImageListCamera(name, dir / name));
  }
  setup.files = CopySessionFiles(template_dir, false);
  return setup;
}

CameraSetup VideoDevices(const std::string& list, const CameraSetupOptions& options) {
  const SessionSpec spec = ReadTemplate(options.template_dir, "v4l2 cameras");
  const std::vector<std::string> items = SplitCommas(list);
  CameraSetup setup;
  for (std::size_t i = 0; i < items.size(); ++i) {
    OpenCvCameraOptions camera = options.v4l2;
    const std::size_t eq = items[i].find('=');
    camera.name = eq != std::string::npos      ? items[i].substr(0, eq)
                  : i < spec.cameras.size()    ? spec.cameras[i]
                                               : fmt::format("cam{}", i);
    camera.device = eq != std::string::npos ? items[i].substr(eq + 1) : items[i];
    if (camera.device.empty()) ThrowUsage(fmt::format("--cameras v4l2:{}: an empty device", list));
    if (camera.width == 0) camera.width = spec.image_width;
    if (camera.height == 0) camera.height = spec.image_height;
    setup.cameras.push_back(OpenOpenCvCamera(camera));
  }
  setup.files = CopySessionFiles(options.template_dir, false);
  return setup;
}

}  // namespace

std::unique_ptr<DeviceClient> ConnectDevice(const std::string& port,
                                            const DeviceClientOptions& options) {
  if (port == "auto") return DetectDevice(ListSerialPorts(), options);
  auto client = std::make_unique<DeviceClient>(Opener(port), options);
  client->Connect();
  return client;
}

std::unique_ptr<DeviceClient> DetectDevice(const std::vector<std::string>& candidates,
                                           const DeviceClientOptions& options) {
  if (candidates.empty()) {
    ThrowIo("--port auto: no serial port found", {},
            "connect the box by USB, or give --port PATH (hoikit device-sim prints its "
            "path)");
  }
  DeviceClientOptions quick = options;
  quick.retries = std::min(options.retries, 1);
  quick.reconnect_s = 0;
  std::vector<std::string> refused;
  for (const std::string& port : candidates) {
    try {
      DeviceClient probe(Opener(port), quick);
      probe.Connect();
    } catch (const Error& e) {
      refused.push_back(fmt::format("{} ({})", port, e.message()));
      continue;
    }
    auto client = std::make_unique<DeviceClient>(Opener(port), options);
    client->Connect();
    return client;
  }
  ThrowIo(fmt::format("--port auto: no hoikit box answers on {}", fmt::join(refused, "; ")),
          {}, "check the box's USB cable and power, or give --port PATH");
}

CameraSetup MakeCameras(const CameraSetupOptions& options) {
  const std::string& spec = options.spec;
  CameraSetup setup;
  if (spec == "sim") {
    auto box = std::make_shared<const VirtualBox>(options.sim);
    setup.cameras = MakeVirtualCameras(box);
    setup.files = [box](const SessionLayout& layout, int calib_views) {
      return box->WriteTruth(layout, calib_views);
    };
    setup.virtual_box = box;
  } else if (spec.starts_with("folder:") && spec.size() > 7) {
    const fs::path dir = spec.substr(7);
    std::error_code ec;
    setup = fs::exists(SessionLayout(dir).SessionYaml(), ec)
                ? ReplaySession(dir)
                : ImageFolders(dir, options.template_dir);
  } else if (spec.starts_with("v4l2:") && spec.size() > 5) {
    setup = VideoDevices(spec.substr(5), options);
  } else {
    ThrowUsage(fmt::format("--cameras {}: not a camera specification", spec),
               "use sim, folder:DIR or v4l2:0,1,2,3 (see hoikit acquire --help)");
  }
  setup.description = spec;
  if (options.drop_rate > 0) {
    for (auto& camera : setup.cameras) {
      camera = WithDroppedFrames(std::move(camera), options.drop_rate, options.drop_seed);
    }
  }
  return setup;
}

void CheckCamerasFitDevice(const CameraSetup& setup, const DeviceIdentity& device,
                           int steps) {
  if (setup.virtual_box) {
    const int world_steps = setup.virtual_box->options().world.steps;
    if (device.steps_per_rev % steps != 0 || world_steps != steps) {
      ThrowUsage(fmt::format("--steps {} does not divide the box's {} motor steps per "
                             "revolution, which the virtual cameras need",
                             steps, device.steps_per_rev),
                 "choose --steps among the divisors of " +
                     std::to_string(device.steps_per_rev) + " (20 = 18 degrees)");
    }
  }
  if (setup.replay_steps > 0 && setup.replay_steps != steps) {
    ThrowUsage(fmt::format("--steps {}: the replayed session has {} steps", steps,
                           setup.replay_steps),
               "use --steps " + std::to_string(setup.replay_steps));
  }
}

}  // namespace hoikit
