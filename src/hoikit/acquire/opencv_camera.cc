#include "hoikit/acquire/opencv_camera.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

bool IsIndex(const std::string& device) {
  return !device.empty() && device.size() <= 3 &&
         std::all_of(device.begin(), device.end(), [](char c) { return c >= '0' && c <= '9'; });
}

class OpenCvCamera final : public CameraSource {
 public:
  explicit OpenCvCamera(const OpenCvCameraOptions& options) : options_(options) {
    const bool opened = IsIndex(options.device)
                            ? capture_.open(std::stoi(options.device), cv::CAP_V4L2)
                            : capture_.open(options.device, cv::CAP_V4L2);
    if (!opened) {
      ThrowIo("cannot open the camera", {options.device, 0, options.name},
              "check the device (v4l2-ctl --list-devices) and that no other program uses it");
    }
    capture_.set(cv::CAP_PROP_BUFFERSIZE, 1);
    if (options.width > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, options.width);
    if (options.height > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, options.height);
    if (options.fps > 0) capture_.set(cv::CAP_PROP_FPS, options.fps);
    if (options.exposure_s > 0) {
      capture_.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2: manual
      capture_.set(cv::CAP_PROP_EXPOSURE, options.exposure_s * 1e4);
    }
    cv::Mat frame;
    for (int i = 0; i <= options.warmup_frames; ++i) capture_.read(frame);
    if (frame.empty()) {
      ThrowIo("the camera opened but delivers no frame", {options.device, 0, options.name},
              "check its cable and power");
    }
    if ((options.width > 0 && frame.cols != options.width) ||
        (options.height > 0 && frame.rows != options.height)) {
      ThrowUsage(fmt::format("camera {} ({}) gives {}x{} images, not the {}x{} asked for",
                             options.name, options.device, frame.cols, frame.rows,
                             options.width, options.height),
                 "choose a resolution the camera supports (v4l2-ctl --list-formats-ext)");
    }
    size_ = frame.size();
  }

  const std::string& Name() const override { return options_.name; }
  std::string Describe() const override {
    return fmt::format("v4l2 {} {}x{}", options_.device, size_.width, size_.height);
  }

  cv::Mat Grab(const FrameRequest&) override {
    cv::Mat stale, frame;
    capture_.read(stale);  // the one that may have waited in the queue
    if (!capture_.read(frame) || frame.empty()) return {};
    if (options_.grey && frame.channels() == 3) {
      cv::Mat grey;
      cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
      return grey;
    }
    return frame;
  }

 private:
  OpenCvCameraOptions options_;
  cv::VideoCapture capture_;
  cv::Size size_;
};

}  // namespace

void OpenCvCameraOptions::Check() const {
  HOIKIT_CHECK_OPTION(OpenCvCameraOptions, width, width >= 0);
  HOIKIT_CHECK_OPTION(OpenCvCameraOptions, height, height >= 0);
  HOIKIT_CHECK_OPTION(OpenCvCameraOptions, fps, fps >= 0);
  HOIKIT_CHECK_OPTION(OpenCvCameraOptions, exposure_s, exposure_s >= 0 && exposure_s < 10);
  HOIKIT_CHECK_OPTION(OpenCvCameraOptions, warmup_frames, warmup_frames >= 0);
}

std::unique_ptr<CameraSource> OpenOpenCvCamera(const OpenCvCameraOptions& options) {
  options.Check();
  return std::make_unique<OpenCvCamera>(options);
}

}  // namespace hoikit
