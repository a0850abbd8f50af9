// What `hoikit acquire` connects to: the box on a serial port (a path, or auto-detected
// among the ports libserialport lists), and the cameras from their specification:
//
//   sim              the simulator's virtual cameras (acquire_sim_cameras.h)
//   folder:DIR       replay: a session folder (its capture/step_NNN/<camera>.png by
//                    step, calib/<camera>/ by view; its session.yaml, markers and
//                    ground truth are copied), or DIR/<camera>/ folders of images
//   v4l2:0,1,2,3     OpenCV VideoCapture devices by index or path, named after the
//   v4l2:left=0,...  template session's cameras (or NAME=DEV; else cam0, cam1, ...)
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hoikit/acquire/device_client.h"
#include "hoikit/acquire/opencv_camera.h"
#include "hoikit/pipeline/acquire_session.h"
#include "hoikit/pipeline/acquire_sim_cameras.h"

namespace hoikit {

// Connects to `port` ("auto": DetectDevice over ListSerialPorts()). Throws Error(kIo)
// as DeviceClient::Connect does.
std::unique_ptr<DeviceClient> ConnectDevice(const std::string& port,
                                            const DeviceClientOptions& options);

// The first of `candidates` that answers HELLO as a hoikit box (each tried with one
// retry and no reconnection). Throws Error(kIo) listing every port tried and why it
// was refused, or saying that there is no serial port at all.
std::unique_ptr<DeviceClient> DetectDevice(const std::vector<std::string>& candidates,
                                           const DeviceClientOptions& options);

struct CameraSetupOptions {
  std::string spec = "sim";  // see above
  // The virtual cameras' world: seed, steps, image size, calibration views.
  BoxSessionOptions sim;
  // v4l2: resolution, frame rate, exposure (name and device come from the spec).
  OpenCvCameraOptions v4l2;
  // A session folder whose session.yaml and markers/ describe the box, for v4l2 and
  // for image folders without a session.yaml.
  std::filesystem::path template_dir;
  double drop_rate = 0;  // frames dropped on purpose (fault injection), 0-1
  std::uint64_t drop_seed = 1;
};

struct CameraSetup {
  CameraSources cameras;
  SessionFilesWriter files;
  std::shared_ptr<const VirtualBox> virtual_box;  // set for `sim`
  int replay_steps = 0;  // folder replay of a session: its num_steps
  std::string description;  // "sim", "folder DIR", "v4l2 0,1,2,3"
};

// Throws Error(kUsage) for a malformed specification or a missing template,
// Error(kIo) when a camera cannot be opened, Error(kBadInput) for an unreadable
// template or replay folder.
CameraSetup MakeCameras(const CameraSetupOptions& options);

// Throws Error(kUsage) when an acquisition of `steps` steps cannot use these cameras
// with this device: virtual cameras need `steps` to divide STEPS_PER_REV (and equal
// the world's steps); a session replay needs its own number of steps.
void CheckCamerasFitDevice(const CameraSetup& setup, const DeviceIdentity& device,
                           int steps);

}  // namespace hoikit
