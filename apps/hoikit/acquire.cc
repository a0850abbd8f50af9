// hoikit acquire: the acquisition box over its serial port (docs/acquisition.md,
// docs/protocol.md). Without an action, or with `menu`, an interactive menu
// (acquire_menu.cc); the scripted actions are
//   auto      automatic acquisition: home, per step rotate, trigger, capture, forces
//   calib     chessboard views from all cameras at once
//   snapshot  one image from all cameras          video   a triggered recording
//   light     a panel's brightness                 rotate  the gripper by N steps
//   home      the gripper to its home switch       status  the box's state and forces
//   forces    the force sensors streamed at a rate, as CSV
#include <cstdio>
#include <memory>

#include "acquire_common.h"
#include "acquire_menu.h"
#include "command_group.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/core/logging.h"
#include "hoikit/pipeline/acquire_auto_stage.h"
#include "hoikit/pipeline/acquire_capture_stage.h"
#include "hoikit/pipeline/acquire_device_actions.h"
#include "hoikit/report/acquire_report.h"

namespace hoikit::cli {
namespace {

struct AutoArgs {
  std::string out;
  int steps = 20;
  MotionOptions motion;
  int fsr_samples = 5;
  int calib_views = 0;
  bool resume = false;
  bool no_return_home = false;
};

void AddMotionOptions(CLI::App* sub, MotionOptions* motion) {
  // Checked by MotionOptions::Check (exit 2 with the range), not by CLI11, so that a
  // script and the menu get the same message.
  sub->add_option("--max-velocity", motion->max_velocity,
                  "Maximum gripper velocity, motor steps/s (1-500)")
      ->capture_default_str();
  sub->add_option("--accel", motion->accel, "Acceleration, motor steps/s^2 (1-5000)")
      ->capture_default_str();
}

void AddAuto(CLI::App& group, const AcquireArgs& args, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "auto",
      "Automatic acquisition (the thesis' automatic mode): home the gripper, then per step rotate, "
      "trigger and capture every camera, read the forces, and write the step (images, "
      "manifest entry, forces) before the next motion; finally return home");
  auto a = std::make_shared<AutoArgs>();
  sub->add_option("--out", a->out, "Session folder (created; or the one of acquire calib)")
      ->required();
  sub->add_option("--steps", a->steps, "Rotation steps over one revolution (20 = 18 deg each); must divide the box's motor "
                  "steps per revolution (status shows them; 3200 for the box)")
      ->check(Between(1, 3600))
      ->capture_default_str();
  AddMotionOptions(sub, &a->motion);
  sub->add_option("--fsr-samples", a->fsr_samples, "Force readings (FSR) averaged per step, readings")
      ->check(Between(1, 1000))
      ->capture_default_str();
  sub->add_option("--calib-views", a->calib_views,
                  "Capture this many chessboard views first (as acquire calib); 0 = none")
      ->check(Between(0, 1000))
      ->capture_default_str();
  sub->add_flag("--resume", a->resume,
                "Continue the acquisition in --out after its last complete step");
  sub->add_flag("--no-return-home", a->no_return_home, "Leave the gripper at the last step");
  sub->callback([&args, a, action] {
    *action = [&args, a] {
      std::unique_ptr<DeviceClient> device = ConnectBox(args);
      CameraSetup setup = OpenCameras(args, a->steps, a->calib_views);
      CheckCamerasFitDevice(setup, device->identity(), a->steps);
      InstallInterruptHandler();
      const std::string source = fmt::format("hoikit acquire --cameras {} auto --steps {}",
                                             args.cameras, a->steps);
      if (a->calib_views > 0 &&
          SessionLayout(a->out).ListCalibImages(setup.cameras.front()->Name()).empty()) {
        CalibCaptureOptions calib;
        calib.views = a->calib_views;
        calib.capture.max_retriggers = args.max_retriggers;
        calib.png_compression = args.png_compression;
        calib.source = source;
        const CalibCaptureSummary s =
            AcquireCalibration(a->out, *device, setup.cameras, setup.files, calib);
        if (!IsQuiet()) std::fprintf(stderr, "%s\n", s.BriefReport().c_str());
      }
      AutoAcquireOptions options;
      options.steps = a->steps;
      options.motion = a->motion;
      options.fsr_samples = a->fsr_samples;
      options.capture.max_retriggers = args.max_retriggers;
      options.png_compression = args.png_compression;
      options.resume = a->resume;
      options.return_home = !a->no_return_home;
      options.source = source;
      options.on_progress = [](const AcquireProgress& p) {
        if (!IsQuiet()) std::fprintf(stderr, "%s\n", FormatAcquireProgress(p).c_str());
      };
      options.stop_requested = InterruptRequested;
      const AcquireSummary summary =
          AcquireAuto(a->out, *device, setup.cameras, setup.files, options);
      PrintAcquireReport(summary, args.json, stdout);
      if (summary.interrupted) {
        std::fprintf(stderr,
                     "hoikit acquire: interrupted with %d of %d steps; continue with "
                     "`hoikit acquire ... auto --resume`\n",
                     summary.steps_captured + summary.steps_resumed, summary.steps);
      }
      return summary.complete ? 0 : 4;
    };
  });
}

void AddCalib(CLI::App& group, const AcquireArgs& args, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "calib", "Chessboard views from every camera at once, into calib/<camera>/NNN.png");
  struct CalibArgs {
    std::string out;
    int views = 24;
    double interval_s = 0;
    bool force = false;
  };
  auto a = std::make_shared<CalibArgs>();
  sub->add_option("--out", a->out, "Session folder (created if missing)")->required();
  sub->add_option("--views", a->views, "Chessboard views")
      ->check(Between(1, 1000))
      ->capture_default_str();
  sub->add_option("--interval-s", a->interval_s,
                  "Pause before each view for moving the board, seconds (real cameras)")
      ->check(Between(0.0, 600.0))
      ->capture_default_str();
  sub->add_flag("--force", a->force, "Replace the session's calibration images");
  sub->callback([&args, a, action] {
    *action = [&args, a] {
      std::unique_ptr<DeviceClient> device = ConnectBox(args);
      CameraSetup setup = OpenCameras(args, SessionSteps(a->out, 20), a->views);
      CalibCaptureOptions options;
      options.views = a->views;
      options.capture.max_retriggers = args.max_retriggers;
      options.png_compression = args.png_compression;
      options.replace = a->force;
      options.source = fmt::format("hoikit acquire --cameras {} calib", args.cameras);
      options.before_view = [a](int view, int views) {
        if (!IsQuiet()) std::fprintf(stderr, "view %d/%d\n", view + 1, views);
        if (a->interval_s > 0) {
          std::this_thread::sleep_for(std::chrono::duration<double>(a->interval_s));
        }
      };
      const CalibCaptureSummary summary =
          AcquireCalibration(a->out, *device, setup.cameras, setup.files, options);
      PrintCalibCaptureReport(summary, args.json, stdout);
      return 0;
    };
  });
}

void AddSnapshotAndVideo(CLI::App& group, const AcquireArgs& args, SubcommandAction* action) {
  auto out = std::make_shared<std::string>();
  CLI::App* snap = group.add_subcommand(
      "snapshot", "One image from every camera into SESSION/snapshots/snap_NNN/");
  snap->add_option("--out", *out, "Session folder")->required();
  snap->callback([&args, out, action] {
    *action = [&args, out] {
      std::unique_ptr<DeviceClient> device = ConnectBox(args);
      CameraSetup setup = OpenCameras(args, 20, 1);
      PrintSnapshotReport(AcquireSnapshot(*out, *device, setup.cameras, args.png_compression),
                          args.json, stdout);
      return 0;
    };
  });
  struct VideoArgs {
    std::string out;
    double seconds = 5;
    VideoOptions video;
  };
  auto v = std::make_shared<VideoArgs>();
  CLI::App* video = group.add_subcommand(
      "video", "Record triggered frames from every camera into SESSION/video/take_NNN/");
  video->add_option("--out", v->out, "Session folder")->required();
  video->add_option("--seconds", v->seconds, "Recording length, seconds")
      ->check(Between(0.001, 86400.0))
      ->capture_default_str();
  video->add_option("--fps", v->video.fps, "Triggers per second")
      ->check(Between(0.001, 60.0))
      ->capture_default_str();
  video->callback([&args, v, action] {
    *action = [&args, v] {
      std::unique_ptr<DeviceClient> device = ConnectBox(args);
      CameraSetup setup = OpenCameras(args, 20, 1);
      v->video.png_compression = args.png_compression;
      const VideoSummary s = RecordVideo(v->out, *device, setup.cameras, v->video, v->seconds);
      PrintVideoReport(s, args.json, stdout);
      return s.error.empty() ? 0 : 4;
    };
  });
}

void AddDeviceActions(CLI::App& group, const AcquireArgs& args, SubcommandAction* action) {
  struct LightArgs {
    int percent = 0;
    std::string panel = "all";
  };
  auto l = std::make_shared<LightArgs>();
  CLI::App* light = group.add_subcommand("light", "Set a light panel's brightness");
  light->add_option("percent", l->percent, "Brightness, percent (0-100)")
      ->required()
      ->check(Between(0, 100));
  light->add_option("--panel", l->panel, "A panel of the box (see status) or `all`")
      ->capture_default_str();
  light->callback([&args, l, action] {
    *action = [&args, l] {
      std::unique_ptr<DeviceClient> device = ConnectBox(args);
      SetLight(*device, l->panel, l->percent);
      std::printf("light %s: %d %%\n", l->panel.c_str(), l->percent);
      return 0;
    };
  });

  struct RotateArgs {
    std::int64_t steps = 0;
    MotionOptions motion;
  };
  auto r = std::make_shared<RotateArgs>();
  CLI::App* rotate = group.add_subcommand(
      "rotate", "Rotate the gripper by STEPS motor steps (signed; homes first if needed)");
  rotate->add_option("steps", r->steps, "Motor steps, signed")->required();
  AddMotionOptions(rotate, &r->motion);
  CLI::App* home = group.add_subcommand("home", "Drive the gripper to its home switch");
  AddMotionOptions(home, &r->motion);
  auto move = [&args, r](bool home_only) {
    std::unique_ptr<DeviceClient> device = ConnectBox(args);
    MoveGripper(*device, home_only ? 0 : r->steps, home_only, r->motion);
    PrintDeviceReport(ReadDeviceState(*device), args.json, stdout);
    return 0;
  };
  rotate->callback([move, action] { *action = [move] { return move(false); }; });
  home->callback([move, action] { *action = [move] { return move(true); }; });

  struct ForcesArgs {
    int rate_hz = 50;
    double seconds = 2;
  };
  auto f = std::make_shared<ForcesArgs>();
  CLI::App* forces = group.add_subcommand(
      "forces", "Stream the force sensors (STREAM) and print t_ms, raw counts and newtons "
                "as CSV on stdout");
  forces->add_option("--rate", f->rate_hz, "Samples per second (1-100)")
      ->check(Between(1, 100))
      ->capture_default_str();
  forces->add_option("--seconds", f->seconds, "How long, seconds")
      ->check(Between(0.001, 3600))
      ->capture_default_str();
  forces->callback([&args, f, action] {
    *action = [&args, f] {
      std::unique_ptr<DeviceClient> device = ConnectBox(args);
      PrintForceSamples(device->identity().sensors,
                        StreamForces(*device, f->rate_hz, f->seconds), stdout);
      return 0;
    };
  });

  CLI::App* status = group.add_subcommand("status", "The box: identity, gripper, forces");
  status->callback([&args, action] {
    *action = [&args] {
      std::unique_ptr<DeviceClient> device = ConnectBox(args);
      PrintDeviceReport(ReadDeviceState(*device), args.json, stdout);
      return 0;
    };
  });
}

}  // namespace

int RunAcquire(int argc, char** argv) {
  CLI::App app(
      "Drive the acquisition box (lights, gripper, force sensors, camera trigger) over "
      "its serial port and capture sessions; an interactive menu without an action",
      "hoikit acquire");
  app.require_subcommand(0, 1);
  app.fallthrough();
  AcquireArgs args;
  AddAcquireOptions(app, &args);
  SubcommandAction action;
  AddAuto(app, args, &action);
  AddCalib(app, args, &action);
  AddSnapshotAndVideo(app, args, &action);
  AddDeviceActions(app, args, &action);
  std::string menu_out = "acquire_session";
  CLI::App* menu = app.add_subcommand("menu", "The interactive menu (also without an action)");
  menu->add_option("--out", menu_out, "Session folder the menu's captures go to")
      ->capture_default_str();
  return RunCommandGroup(app, argc, argv, action,
                         [&] { return RunAcquireMenu(args, menu_out, stdin, stdout); });
}

}  // namespace hoikit::cli
