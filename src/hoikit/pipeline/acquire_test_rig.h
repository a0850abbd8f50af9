// For the acquisition tests: a small virtual box (320x180 images, 4 steps, 2
// calibration views), a fake device on a pseudo-terminal, a fast client, and the
// byte comparison of two sessions' step files.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hoikit/acquire/serial_transport.h"
#include "hoikit/acquire/testing/fake_box_device.h"
#include "hoikit/pipeline/acquire_sim_cameras.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit::testing {

inline BoxSessionOptions SmallBoxOptions(int steps = 4, int views = 2) {
  BoxSessionOptions options;
  options.world.steps = steps;
  options.world.lens.width = 320;
  options.world.lens.height = 180;
  options.calib.views = views;
  return options;
}

inline DeviceClientOptions FastClientOptions() {
  DeviceClientOptions options;
  options.timeout_s = 0.05;
  options.retries = 5;
  options.reconnect_s = 2.0;
  options.reconnect_interval_s = 0.02;
  return options;
}

inline std::unique_ptr<DeviceClient> ConnectTo(const FakeBoxDevice& box,
                                               DeviceClientOptions options = FastClientOptions()) {
  const std::string port = box.port();
  auto client =
      std::make_unique<DeviceClient>([port] { return OpenSerialPort(port); }, options);
  client->Connect();
  return client;
}

// The files of `a` and `b` below `relative` (recursively) that differ or exist in only
// one of them, compared byte for byte.
inline std::vector<std::string> DifferentFiles(const std::filesystem::path& a,
                                               const std::filesystem::path& b,
                                               const std::string& relative) {
  namespace fs = std::filesystem;
  std::vector<std::string> different;
  auto list = [&](const fs::path& root) {
    std::vector<std::string> names;
    std::error_code ec;
    if (!fs::exists(root / relative, ec)) return names;
    if (fs::is_regular_file(root / relative)) return std::vector<std::string>{relative};
    for (const auto& e : fs::recursive_directory_iterator(root / relative)) {
      if (e.is_regular_file()) names.push_back(fs::relative(e.path(), root).string());
    }
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> in_a = list(a), in_b = list(b);
  if (in_a != in_b) different.push_back(relative + " (different file lists)");
  for (const std::string& name : in_a) {
    if (ReadText(a / name) != ReadText(b / name)) different.push_back(name);
  }
  return different;
}

}  // namespace hoikit::testing
