// `hoikit acquire auto`: the automatic acquisition of seed 004 §5.1. Home the gripper,
// then for each of `steps` steps over one revolution: rotate to the step, trigger and
// capture every camera (retriggering for dropped frames), read the force sensors
// (several FSR readings averaged), and commit the step to the session — images,
// manifest entry, forces — before the next motion (acquire_session.h); finally return
// home. With `resume`, the steps the manifest already lists are skipped and the
// gripper goes from home to the first missing step. A disconnection or a fault during
// a step repeats the step from a known position (acquire_motion.h: MoveTo).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hoikit/acquire/camera_capture.h"
#include "hoikit/acquire/device_client.h"
#include "hoikit/pipeline/acquire_motion.h"
#include "hoikit/pipeline/acquire_session.h"

namespace hoikit {

// What the stage tells its caller as it goes (the CLI prints it on stderr).
struct AcquireProgress {
  enum class Event { kHoming, kMoving, kStepDone, kStepRepeated, kReturningHome };
  Event event = Event::kMoving;
  int step = 0;   // 0-based
  int steps = 0;  // planned
  double angle_deg = 0;  // the step's gripper angle, degrees
  std::vector<std::string> sensors;
  std::vector<double> force_n;  // kStepDone: the averaged readings, newtons
  int retriggers = 0;           // kStepDone
  double step_seconds = 0;      // kStepDone: wall time of the step
  std::string note;             // kStepRepeated: why
};

struct AutoAcquireOptions {
  int steps = 20;  // over one revolution; the device's steps per revolution are split
                   // evenly (step k at round(k * STEPS_PER_REV / steps) motor steps)
  MotionOptions motion;
  int fsr_samples = 5;      // FSR readings averaged per step
  int max_step_attempts = 3;  // captures of one step after disconnections, then fail
  CaptureOptions capture;
  int png_compression = 1;  // zlib level 0-9
  bool resume = false;
  bool return_home = true;
  std::string source;  // recorded in session.yaml (the command line)
  std::function<void(const AcquireProgress&)> on_progress;  // may be empty
  // Asked after each step (Ctrl-C); when true the acquisition stops there, resumable.
  std::function<bool()> stop_requested;

  void Check() const;
};

struct AcquireSummary {
  std::string session;
  int steps = 0;           // planned
  int steps_captured = 0;  // by this run
  int steps_resumed = 0;   // already in the manifest when it started
  bool complete = false;   // every step is in the manifest
  bool interrupted = false;
  LinkCounters link;       // this run's protocol faults
  MotionStats motion;
  int retriggers = 0;
  int dropped_frames = 0;
  int steps_repeated = 0;  // step captures started again after a disconnection
  // Wall time, seconds: total, and per part over all steps.
  double seconds = 0;
  double seconds_capture = 0;  // trigger and grab
  double seconds_forces = 0;   // FSR readings
  double seconds_write = 0;    // images, manifest, force files

  // One paragraph: steps, faults, time.
  std::string BriefReport() const;
};

// Throws Error(kUsage) for bad options or a session that cannot be resumed, Error(kIo)
// when the device stops answering or a camera keeps dropping frames (the steps done so
// far stay committed), Error(kIo) naming the path when the session cannot be written.
AcquireSummary AcquireAuto(const std::filesystem::path& session, DeviceClient& device,
                           CameraSources& cameras, const SessionFilesWriter& files,
                           const AutoAcquireOptions& options);

// Throws Error(kUsage) naming the first camera whose image is not the session's size.
void CheckImageSizes(const CameraSources& cameras, const std::vector<cv::Mat>& images,
                     const SessionSpec& spec);

// Motor position of step `step` of `steps` over a revolution of `steps_per_rev`.
std::int64_t StepPosition(int step, int steps, int steps_per_rev);

}  // namespace hoikit
