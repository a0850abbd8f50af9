#include "hoikit/pipeline/acquire_capture_stage.h"

#include <fmt/format.h>

#include "hoikit/core/error.h"
#include "hoikit/io/base/png_file.h"
#include "hoikit/pipeline/acquire_auto_stage.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

namespace fs = std::filesystem;

void CalibCaptureOptions::Check() const {
  if (views < 1 || views > 1000) ThrowUsage(fmt::format("--views = {} is outside [1, 1000]", views));
  capture.Check();
  if (png_compression < 0 || png_compression > 9) {
    ThrowUsage(fmt::format("--png-compression = {} is outside [0, 9]", png_compression));
  }
}

std::string CalibCaptureSummary::BriefReport() const {
  return fmt::format("Calibration capture: {} views ({} images) in {}, {} retriggers, {:.1f} s.",
                     views, images, session, retriggers, seconds);
}

CalibCaptureSummary AcquireCalibration(const fs::path& session, DeviceClient& device,
                                       CameraSources& cameras,
                                       const SessionFilesWriter& files,
                                       const CalibCaptureOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  const SessionLayout layout(session);
  for (const auto& camera : cameras) {
    if (!layout.ListCalibImages(camera->Name()).empty() && !options.replace) {
      ThrowUsage(fmt::format("{} already has calibration images of camera {}",
                             session.string(), camera->Name()),
                 "--force replaces them");
    }
  }
  const SessionSpec spec = UpdateSessionYaml(layout, files(layout, options.views),
                                             [&](SessionSpec& s) {
                                               s.calib_views = options.views;
                                               if (s.source.empty()) s.source = options.source;
                                             });
  for (const auto& camera : cameras) {
    std::error_code ec;
    fs::remove_all(layout.CalibDir(camera->Name()), ec);
  }
  CalibCaptureSummary summary;
  summary.session = session.string();
  const DeviceStatus status = device.Status();
  for (int v = 0; v < options.views; ++v) {
    if (options.before_view) options.before_view(v, options.views);
    const FrameRequest request{FrameKind::kCalibration, v, status.position,
                               device.identity().steps_per_rev};
    const CapturedFrames frames = CaptureAll(
        cameras, request, [&] { return device.Trigger(); }, options.capture);
    CheckImageSizes(cameras, frames.images, spec);
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      WritePng(layout.CalibImage(cameras[c]->Name(), v), frames.images[c],
               options.png_compression);
    }
    summary.retriggers += frames.retriggers;
    summary.dropped_frames += frames.dropped;
    summary.images += static_cast<int>(cameras.size());
    ++summary.views;
    if (options.on_view) options.on_view(v, options.views);
  }
  summary.seconds = SecondsSince(start);
  return summary;
}

SnapshotSummary AcquireSnapshot(const fs::path& session, DeviceClient& device,
                                CameraSources& cameras, int png_compression) {
  const fs::path dir = session / "snapshots";
  int n = 0;
  std::error_code ec;
  while (fs::exists(dir / ("snap_" + IndexName(n)), ec)) ++n;
  SnapshotSummary summary;
  summary.folder = dir / ("snap_" + IndexName(n));
  const DeviceStatus status = device.Status();
  const int rev = device.identity().steps_per_rev;
  const CapturedFrames frames =
      CaptureAll(cameras, {FrameKind::kSnapshot, n, status.position, rev},
                 [&] { return device.Trigger(); }, {});
  const fs::path partial = dir / (".snap_" + IndexName(n) + ".partial");
  fs::remove_all(partial, ec);
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    WritePng(partial / (cameras[c]->Name() + ".png"), frames.images[c], png_compression);
  }
  fs::rename(partial, summary.folder, ec);
  if (ec) ThrowIo("cannot rename the snapshot folder: " + ec.message(), {summary.folder.string()});
  summary.images = static_cast<int>(cameras.size());
  summary.retriggers = frames.retriggers;
  summary.position = status.position;
  summary.angle_deg = 360.0 * static_cast<double>(status.position) / rev;
  return summary;
}

}  // namespace hoikit
