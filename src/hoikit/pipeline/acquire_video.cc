#include "hoikit/pipeline/acquire_video.h"

#include <fmt/format.h>

#include <chrono>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/png_file.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string FrameName(int frame) { return fmt::format("{:06d}.png", frame); }

}  // namespace

void VideoOptions::Check() const {
  if (!(fps > 0 && fps <= 60)) ThrowUsage(fmt::format("--fps = {} is outside (0, 60]", fps));
  if (png_compression < 0 || png_compression > 9) {
    ThrowUsage(fmt::format("--png-compression = {} is outside [0, 9]", png_compression));
  }
}

VideoRecorder::VideoRecorder(const fs::path& session, DeviceClient& device,
                             CameraSources& cameras, VideoOptions options)
    : session_(session), device_(device), cameras_(cameras), options_(options) {
  options_.Check();
}

VideoRecorder::~VideoRecorder() {
  if (thread_.joinable()) Stop();
}

void VideoRecorder::Start() {
  if (thread_.joinable()) return;  // recording, or stopped and not yet Stop()ped
  const fs::path videos = session_ / "video";
  int n = 0;
  std::error_code ec;
  while (fs::exists(videos / ("take_" + IndexName(n)), ec)) ++n;
  summary_ = {};
  summary_.folder = videos / ("take_" + IndexName(n));
  fs::create_directories(summary_.folder, ec);
  if (ec) ThrowIo("cannot create the video folder: " + ec.message(), {summary_.folder.string()});
  rows_.assign(cameras_.size(), {});
  stop_ = false;
  running_ = true;
  thread_ = std::thread([this] { Run(); });
}

VideoSummary VideoRecorder::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
  std::lock_guard lock(mutex_);
  return summary_;
}

void VideoRecorder::WriteTimestamps() {
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    CsvWriter csv({"frame", "timestamp"});
    csv.AddComment("Trigger time of each frame on the acquisition box's clock, seconds.");
    for (const auto& [frame, t] : rows_[c]) csv.AddRow({std::to_string(frame), FormatDouble(t)});
    WriteFileAtomic(summary_.folder / "timestamps" / (cameras_[c]->Name() + ".csv"), csv.str());
  }
}

void VideoRecorder::Run() {
  const auto start = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.fps));
  auto next = start;
  auto last_flush = start;
  const int rev = device_.identity().steps_per_rev;
  try {
    for (int frame = 0; !stop_; ++frame) {
      std::this_thread::sleep_until(next);
      const auto fired = Clock::now();
      if (frame > 0 && fired - next > period / 2) {
        std::lock_guard lock(mutex_);
        ++summary_.late_triggers;
      }
      next = std::max(next + period, fired);
      const DeviceStatus status = device_.Status();
      const TriggerPulse pulse = device_.Trigger();
      std::vector<cv::Mat> images(cameras_.size());
      const FrameRequest request{FrameKind::kVideo, frame, status.position, rev, pulse.index};
      ParallelFor(0, cameras_.size(), [&](std::size_t c) { images[c] = cameras_[c]->Grab(request); });
      std::lock_guard lock(mutex_);
      ++summary_.triggers;
      for (std::size_t c = 0; c < cameras_.size(); ++c) {
        if (images[c].empty()) {
          ++summary_.dropped_frames;
          continue;
        }
        WritePng(summary_.folder / cameras_[c]->Name() / FrameName(frame), images[c],
                 options_.png_compression);
        rows_[c].emplace_back(frame, pulse.t_ms / 1000.0);
        ++summary_.frames;
      }
      if (Clock::now() - last_flush > std::chrono::seconds(1)) {
        WriteTimestamps();
        last_flush = Clock::now();
      }
    }
  } catch (const Error& e) {
    std::lock_guard lock(mutex_);
    summary_.error = FormatError(e);
  }
  std::lock_guard lock(mutex_);
  try {
    WriteTimestamps();
  } catch (const Error& e) {
    if (summary_.error.empty()) summary_.error = FormatError(e);
  }
  summary_.seconds = SecondsSince(start);
  summary_.achieved_fps = summary_.seconds > 0 ? summary_.triggers / summary_.seconds : 0;
  running_ = false;
}

VideoSummary RecordVideo(const fs::path& session, DeviceClient& device, CameraSources& cameras,
                         const VideoOptions& options, double seconds) {
  if (!(seconds > 0)) ThrowUsage(fmt::format("--seconds = {} must be positive", seconds));
  VideoRecorder recorder(session, device, cameras, options);
  recorder.Start();
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(seconds));
  while (recorder.running() && Clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return recorder.Stop();
}

}  // namespace hoikit
