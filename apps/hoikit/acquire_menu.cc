#include "acquire_menu.h"

#include <fmt/format.h>

#include <cstring>
#include <memory>
#include <optional>

#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/pipeline/acquire_auto_stage.h"
#include "hoikit/pipeline/acquire_capture_stage.h"
#include "hoikit/pipeline/acquire_device_actions.h"
#include "hoikit/pipeline/acquire_video.h"
#include "hoikit/report/acquire_report.h"

namespace hoikit::cli {
namespace {

class Menu {
 public:
  Menu(const AcquireArgs& args, std::string session, FILE* in, FILE* out)
      : args_(args), session_(std::move(session)), in_(in), out_(out) {}

  int Run() {
    device_ = ConnectBox(args_);
    for (;;) {
      PrintChoices();
      const std::optional<std::string> choice = Ask("choice");
      if (!choice || *choice == "0" || *choice == "q") break;
      try {
        Dispatch(*choice);
      } catch (const Error& e) {
        std::fprintf(out_, "error: %s\n", e.what());
      }
    }
    if (recorder_) PrintVideoReport(recorder_->Stop(), false, out_);
    std::fprintf(out_, "bye\n");
    return 0;
  }

 private:
  void PrintChoices() {
    const DeviceIdentity& id = device_->identity();
    std::fprintf(out_,
                 "\nhoikit acquire: box %s on %s, cameras %s, session %s\n"
                 "  1  single image from all cameras\n"
                 "  2  %s\n"
                 "  3  light intensity\n"
                 "  4  rotate the gripper\n"
                 "  5  home the gripper\n"
                 "  6  automatic acquisition (%d steps, %d steps/s)\n"
                 "  7  calibration capture (%d views)\n"
                 "  8  status and forces\n"
                 "  9  session folder\n"
                 "  0  quit\n",
                 id.serial.c_str(), device_->port_name().c_str(), args_.cameras.c_str(),
                 session_.c_str(), recorder_ ? "stop the video" : "start a video", steps_,
                 motion_.max_velocity, views_);
  }

  // The next line, trimmed; nullopt at the end of the input.
  std::optional<std::string> Ask(const std::string& prompt) {
    std::fprintf(out_, "%s> ", prompt.c_str());
    std::fflush(out_);
    char line[512];
    if (!std::fgets(line, sizeof(line), in_)) return std::nullopt;
    std::string text(line);
    while (!text.empty() && std::strchr(" \t\r\n", text.back())) text.pop_back();
    while (!text.empty() && std::strchr(" \t", text.front())) text.erase(0, 1);
    return text;
  }

  // A number in [min, max]; the default when the answer is empty.
  long AskNumber(const std::string& prompt, long min, long max, long fallback) {
    const std::optional<std::string> answer =
        Ask(fmt::format("{} ({}-{}) [{}]", prompt, min, max, fallback));
    if (!answer || answer->empty()) return fallback;
    char* end = nullptr;
    const long value = std::strtol(answer->c_str(), &end, 10);
    if (*end != '\0' || value < min || value > max) {
      ThrowUsage(fmt::format("{}: `{}` is not a whole number in {}-{}", prompt, *answer, min, max));
    }
    return value;
  }

  void Dispatch(const std::string& choice) {
    if (recorder_ && choice != "2" && choice != "8") {
      ThrowUsage("a video is being recorded: stop it first (2)");
    }
    if (choice == "1") {
      PrintSnapshotReport(AcquireSnapshot(session_, *device_, Cameras(), args_.png_compression),
                          false, out_);
    } else if (choice == "2") {
      ToggleVideo();
    } else if (choice == "3") {
      const std::string panels = fmt::format("{}", fmt::join(device_->identity().panels, ", "));
      std::optional<std::string> panel = Ask("panel (" + panels + ", all) [all]");
      if (!panel || panel->empty()) panel = "all";
      const int percent = static_cast<int>(AskNumber("percent", 0, 100, 100));
      SetLight(*device_, *panel, percent);
      std::fprintf(out_, "light %s: %d %%\n", panel->c_str(), percent);
    } else if (choice == "4") {
      const long steps = AskNumber("motor steps (signed)", -1000000, 1000000, 160);
      MoveGripper(*device_, steps, false, motion_);
      PrintDeviceReport(ReadDeviceState(*device_), false, out_);
    } else if (choice == "5") {
      MoveGripper(*device_, 0, true, motion_);
      PrintDeviceReport(ReadDeviceState(*device_), false, out_);
    } else if (choice == "6") {
      Automatic();
    } else if (choice == "7") {
      Calibration();
    } else if (choice == "8") {
      if (recorder_) ThrowUsage("the box belongs to the video until it stops (2)");
      PrintDeviceReport(ReadDeviceState(*device_), false, out_);
    } else if (choice == "9") {
      const std::optional<std::string> folder = Ask("session folder [" + session_ + "]");
      if (folder && !folder->empty()) session_ = *folder;
      std::fprintf(out_, "session: %s\n", session_.c_str());
    } else {
      std::fprintf(out_, "no such choice: %s\n", choice.c_str());
    }
  }

  CameraSources& Cameras() {
    if (!cameras_ || cameras_steps_ != steps_ || cameras_views_ != views_) {
      cameras_ = std::make_unique<CameraSetup>(OpenCameras(args_, steps_, views_));
      cameras_steps_ = steps_;
      cameras_views_ = views_;
    }
    return cameras_->cameras;
  }

  void ToggleVideo() {
    if (recorder_) {
      PrintVideoReport(recorder_->Stop(), false, out_);
      recorder_.reset();
      return;
    }
    VideoOptions options;
    options.fps = static_cast<double>(AskNumber("frames per second", 1, 60, 5));
    options.png_compression = args_.png_compression;
    recorder_ = std::make_unique<VideoRecorder>(session_, *device_, Cameras(), options);
    recorder_->Start();
    std::fprintf(out_, "recording; choose 2 to stop\n");
  }

  void Automatic() {
    steps_ = static_cast<int>(AskNumber("steps over a revolution", 1, 3600, steps_));
    motion_.max_velocity =
        static_cast<int>(AskNumber("max velocity, steps/s", 1, 500, motion_.max_velocity));
    const std::optional<std::string> resume = Ask("resume the session's acquisition? [n]");
    CameraSources& cameras = Cameras();
    CheckCamerasFitDevice(*cameras_, device_->identity(), steps_);
    AutoAcquireOptions options;
    options.steps = steps_;
    options.motion = motion_;
    options.resume = resume && (*resume == "y" || *resume == "yes");
    options.capture.max_retriggers = args_.max_retriggers;
    options.png_compression = args_.png_compression;
    options.source = fmt::format("hoikit acquire --cameras {} menu (automatic, {} steps)",
                                 args_.cameras, steps_);
    FILE* out = out_;
    options.on_progress = [out](const AcquireProgress& p) {
      std::fprintf(out, "%s\n", FormatAcquireProgress(p).c_str());
      std::fflush(out);
    };
    ClearInterrupt();
    InstallInterruptHandler();
    options.stop_requested = InterruptRequested;
    struct Restore {
      ~Restore() { RestoreInterruptHandler(); }
    } restore;
    PrintAcquireReport(AcquireAuto(session_, *device_, cameras, cameras_->files, options),
                       false, out_);
  }

  void Calibration() {
    views_ = static_cast<int>(AskNumber("views", 1, 1000, views_));
    steps_ = SessionSteps(session_, steps_);  // the world of the session's acquisition
    const std::optional<std::string> replace = Ask("replace existing views? [n]");
    CameraSources& cameras = Cameras();
    CalibCaptureOptions options;
    options.views = views_;
    options.replace = replace && (*replace == "y" || *replace == "yes");
    options.capture.max_retriggers = args_.max_retriggers;
    options.png_compression = args_.png_compression;
    options.source = fmt::format("hoikit acquire --cameras {} menu (calibration)", args_.cameras);
    if (!cameras_->virtual_box) {  // a person moves the board between views
      options.before_view = [this](int view, int views) {
        Ask(fmt::format("view {}/{}: place the board, then Enter", view + 1, views));
      };
    }
    FILE* out = out_;
    options.on_view = [out](int view, int views) {
      std::fprintf(out, "view %d/%d captured\n", view + 1, views);
    };
    PrintCalibCaptureReport(
        AcquireCalibration(session_, *device_, cameras, cameras_->files, options), false, out_);
  }

  const AcquireArgs& args_;
  std::string session_;
  FILE* in_;
  FILE* out_;
  std::unique_ptr<DeviceClient> device_;
  std::unique_ptr<CameraSetup> cameras_;
  int cameras_steps_ = 0, cameras_views_ = 0;
  int steps_ = 20, views_ = 24;
  MotionOptions motion_;
  std::unique_ptr<VideoRecorder> recorder_;
};

}  // namespace

int RunAcquireMenu(const AcquireArgs& args, const std::string& session, FILE* in, FILE* out) {
  return Menu(args, session, in, out).Run();
}

}  // namespace hoikit::cli
