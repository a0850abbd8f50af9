// Single captures from every camera at once, triggered by the box: the chessboard
// views of `hoikit acquire calib` (calib/<camera>/NNN.png, seed 004 §5.2.1: all four
// cameras see the board together) and the snapshots of the menu and `hoikit acquire
// snapshot` (snapshots/snap_NNN/<camera>.png). Each image is written atomically.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "hoikit/acquire/camera_capture.h"
#include "hoikit/acquire/device_client.h"
#include "hoikit/pipeline/acquire_session.h"

namespace hoikit {

struct CalibCaptureOptions {
  int views = 24;  // chessboard views, each from every camera
  CaptureOptions capture;
  int png_compression = 1;
  bool replace = false;  // replace calibration images already in the session
  std::string source;    // recorded in session.yaml
  // Called before view `view` is triggered (0-based): e.g. to let the operator move
  // the board. May be empty (virtual cameras need no pause).
  std::function<void(int view, int views)> before_view;
  std::function<void(int view, int views)> on_view;  // after it is written; may be empty

  void Check() const;
};

struct CalibCaptureSummary {
  std::string session;
  int views = 0;
  int images = 0;
  int retriggers = 0;
  int dropped_frames = 0;
  double seconds = 0;

  std::string BriefReport() const;
};

// Writes session.yaml (calib_views = views; acquire_session.h), the session's fixed
// files and the views. Throws Error(kUsage) when the session already has calibration
// images and !replace, Error(kIo) as AcquireAuto does.
CalibCaptureSummary AcquireCalibration(const std::filesystem::path& session,
                                       DeviceClient& device, CameraSources& cameras,
                                       const SessionFilesWriter& files,
                                       const CalibCaptureOptions& options);

struct SnapshotSummary {
  std::filesystem::path folder;  // SESSION/snapshots/snap_NNN
  int images = 0;
  int retriggers = 0;
  std::int64_t position = 0;  // motor steps at the trigger
  double angle_deg = 0;
};

// One image from every camera into the next free snapshots/snap_NNN/ of `session`.
SnapshotSummary AcquireSnapshot(const std::filesystem::path& session, DeviceClient& device,
                                CameraSources& cameras, int png_compression = 1);

}  // namespace hoikit
