#include "hoikit/pipeline/acquire_auto_stage.h"

#include <fmt/format.h>

#include <numbers>

#include "hoikit/core/error.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {
namespace {

using Clock = std::chrono::steady_clock;

LinkCounters Difference(const LinkCounters& now, const LinkCounters& before) {
  return {now.requests - before.requests,     now.retries - before.retries,
          now.timeouts - before.timeouts,     now.garbled - before.garbled,
          now.device_errors - before.device_errors, now.reconnects - before.reconnects};
}

struct ForceMean {
  std::vector<double> force_n, raw;
};

AcquireProgress At(AcquireProgress::Event event, int step = 0) {
  AcquireProgress p;
  p.event = event;
  p.step = step;
  return p;
}

ForceMean ReadForces(DeviceClient& device, int samples) {
  const std::size_t n = device.identity().sensors.size();
  ForceMean mean{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (int i = 0; i < samples; ++i) {
    const FsrReading reading = device.ReadFsr();
    for (std::size_t s = 0; s < n; ++s) {
      mean.force_n[s] += reading.force_n[s] / samples;
      mean.raw[s] += static_cast<double>(reading.raw[s]) / samples;
    }
  }
  return mean;
}

}  // namespace

void CheckImageSizes(const CameraSources& cameras, const std::vector<cv::Mat>& images,
                     const SessionSpec& spec) {
  for (std::size_t c = 0; c < images.size(); ++c) {
    if (images[c].cols != spec.image_width || images[c].rows != spec.image_height) {
      ThrowUsage(fmt::format("camera {} delivers {}x{} images; the session's are {}x{}",
                             cameras[c]->Name(), images[c].cols, images[c].rows,
                             spec.image_width, spec.image_height),
                 "set the cameras' resolution to the session's (--width, --height)");
    }
  }
}

void AutoAcquireOptions::Check() const {
  if (steps < 1 || steps > 3600) {
    ThrowUsage(fmt::format("--steps = {} is outside [1, 3600]", steps));
  }
  motion.Check();
  capture.Check();
  if (fsr_samples < 1 || fsr_samples > 1000) {
    ThrowUsage(fmt::format("--fsr-samples = {} is outside [1, 1000]", fsr_samples));
  }
  if (max_step_attempts < 1) ThrowUsage("AutoAcquireOptions::max_step_attempts must be >= 1");
  if (png_compression < 0 || png_compression > 9) {
    ThrowUsage(fmt::format("--png-compression = {} is outside [0, 9]", png_compression));
  }
}

std::string AcquireSummary::BriefReport() const {
  return fmt::format(
      "Acquisition: {}/{} steps in {} ({} this run, {} resumed){}, {:.1f} s. Link: {} "
      "retries, {} timeouts, {} garbled lines, {} reconnects. Cameras: {} retriggers. "
      "Motion: {} recoveries, {} stalls.",
      steps_captured + steps_resumed, steps, session, steps_captured, steps_resumed,
      interrupted ? ", interrupted" : "", seconds, link.retries, link.timeouts,
      link.garbled, link.reconnects, retriggers, motion.recoveries, motion.stalls);
}

std::int64_t StepPosition(int step, int steps, int steps_per_rev) {
  return (static_cast<std::int64_t>(step) * steps_per_rev + steps / 2) / steps;
}

AcquireSummary AcquireAuto(const std::filesystem::path& session, DeviceClient& device,
                           CameraSources& cameras, const SessionFilesWriter& files,
                           const AutoAcquireOptions& options) {
  options.Check();
  const Clock::time_point start = Clock::now();
  const LinkCounters link_before = device.counters();
  const DeviceIdentity& id = device.identity();
  AcquireSummary summary;
  summary.session = session.string();
  summary.steps = options.steps;

  // The session first: an unwritable folder fails before anything moves.
  const SessionLayout layout(session);
  CaptureManifestHeader header;
  header.steps = options.steps;
  header.steps_per_rev = id.steps_per_rev;
  for (const auto& camera : cameras) header.cameras.push_back(camera->Name());
  header.sensors = id.sensors;
  header.device_serial = id.serial;
  header.device_firmware = id.firmware;
  header.max_velocity = options.motion.max_velocity;
  header.accel = options.motion.accel;
  header.fsr_samples = options.fsr_samples;
  CaptureSession capture(layout, header, options.resume);
  const SessionSpec spec = UpdateSessionYaml(layout, files(layout, 0), [&](SessionSpec& s) {
    s.num_steps = options.steps;
    s.step_rotation_rad = 2 * std::numbers::pi / options.steps;
    s.source = options.source;
    // The views an earlier `acquire calib` wrote, not the cameras' world's.
    s.calib_views = static_cast<int>(layout.ListCalibImages(header.cameras.front()).size());
  });
  summary.steps_resumed = static_cast<int>(capture.manifest().steps.size());

  auto progress = [&](AcquireProgress p) {
    p.steps = options.steps;
    p.sensors = id.sensors;
    if (options.on_progress) options.on_progress(p);
  };
  auto angle_deg = [&](std::int64_t position) {
    return 360.0 * static_cast<double>(position) / id.steps_per_rev;
  };

  progress(At(AcquireProgress::Event::kHoming));
  HomeGripper(device, options.motion, &summary.motion);
  for (int k = 0; k < options.steps; ++k) {
    if (capture.HasStep(k)) continue;
    const Clock::time_point step_start = Clock::now();
    const std::int64_t target = StepPosition(k, options.steps, id.steps_per_rev);
    for (int attempt = 0;; ++attempt) {
      if (attempt == options.max_step_attempts) {
        ThrowIo(fmt::format("step {} could not be captured in {} attempts: the link kept "
                            "breaking",
                            k, attempt),
                {device.port_name()}, "check the cable, then --resume");
      }
      AcquireProgress moving = At(AcquireProgress::Event::kMoving, k);
      moving.angle_deg = angle_deg(target);
      progress(moving);
      const int reconnects_before = device.counters().reconnects;
      const DeviceStatus at = MoveTo(device, target, options.motion, &summary.motion);

      Clock::time_point t = Clock::now();
      FrameRequest request{FrameKind::kCapture, k, at.position, id.steps_per_rev};
      const CapturedFrames frames = CaptureAll(
          cameras, request, [&] { return device.Trigger(); }, options.capture);
      summary.seconds_capture += SecondsSince(t);
      CheckImageSizes(cameras, frames.images, spec);
      t = Clock::now();
      const ForceMean forces = ReadForces(device, options.fsr_samples);
      summary.seconds_forces += SecondsSince(t);

      // A reconnection during the step may hide a reset: the step counts only when the
      // gripper is still where the images were taken.
      if (device.counters().reconnects != reconnects_before) {
        const DeviceStatus now = device.Status();
        if (now.position != target || !now.homed || now.moving) {
          ++summary.steps_repeated;
          AcquireProgress repeated = At(AcquireProgress::Event::kStepRepeated, k);
          repeated.note = "the link was lost and the gripper moved; repeating the step";
          progress(repeated);
          continue;
        }
      }
      CaptureStepRecord record;
      record.step = k;
      record.position = at.position;
      record.rotation_rad = 2 * std::numbers::pi * static_cast<double>(at.position) /
                            id.steps_per_rev;
      record.trigger = frames.pulses.back().index;
      record.device_t_ms = frames.pulses.back().t_ms;
      record.time = UtcTimestamp();
      record.retriggers = frames.retriggers;
      record.force_n = forces.force_n;
      record.raw = forces.raw;
      t = Clock::now();
      capture.CommitStep(record, frames.images, options.png_compression);
      summary.seconds_write += SecondsSince(t);
      summary.retriggers += frames.retriggers;
      summary.dropped_frames += frames.dropped;
      ++summary.steps_captured;

      AcquireProgress done = At(AcquireProgress::Event::kStepDone, k);
      done.angle_deg = angle_deg(at.position);
      done.force_n = forces.force_n;
      done.retriggers = frames.retriggers;
      done.step_seconds = SecondsSince(step_start);
      progress(done);
      break;
    }
    if (options.stop_requested && options.stop_requested()) {
      summary.interrupted = true;
      break;
    }
  }
  summary.complete =
      static_cast<int>(capture.manifest().steps.size()) == options.steps;
  if (options.return_home && !summary.interrupted) {
    progress(At(AcquireProgress::Event::kReturningHome));
    HomeGripper(device, options.motion, &summary.motion);
  }
  summary.link = Difference(device.counters(), link_before);
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
