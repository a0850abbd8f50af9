// Capturing from every camera with retriggering, the dropped-frame injection, and the
// folder and OpenCV sources' refusals.
#include "hoikit/acquire/camera_capture.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "hoikit/acquire/dropped_frames.h"
#include "hoikit/acquire/folder_camera.h"
#include "hoikit/acquire/opencv_camera.h"
#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;

// Returns a 4x4 image filled with the trigger number; drops the attempts listed.
class ScriptedCamera final : public CameraSource {
 public:
  ScriptedCamera(std::string name, std::set<int> dropped_attempts)
      : name_(std::move(name)), dropped_(std::move(dropped_attempts)) {}
  const std::string& Name() const override { return name_; }
  std::string Describe() const override { return "scripted"; }
  cv::Mat Grab(const FrameRequest& request) override {
    ++grabs;
    if (dropped_.count(request.attempt)) return {};
    return cv::Mat(4, 4, CV_8UC1, cv::Scalar(static_cast<double>(request.trigger)));
  }
  int grabs = 0;

 private:
  std::string name_;
  std::set<int> dropped_;
};

struct Trigger {
  std::uint32_t count = 0;
  TriggerPulse operator()() { return {++count, 1000 * count}; }
};

TEST(CaptureAll, RetriggersOnlyForTheCamerasThatDropped) {
  CameraSources cameras;
  cameras.push_back(std::make_unique<ScriptedCamera>("left", std::set<int>{}));
  cameras.push_back(std::make_unique<ScriptedCamera>("right", std::set<int>{0, 1}));
  cameras.push_back(std::make_unique<ScriptedCamera>("top", std::set<int>{0}));
  Trigger trigger;
  const CapturedFrames frames =
      CaptureAll(cameras, {FrameKind::kCapture, 3}, std::ref(trigger), {});
  EXPECT_EQ(frames.retriggers, 2);
  EXPECT_EQ(frames.dropped, 3);
  ASSERT_EQ(frames.pulses.size(), 3u);
  EXPECT_EQ(frames.images[0].at<unsigned char>(0, 0), 1);  // the first trigger's
  EXPECT_EQ(frames.images[1].at<unsigned char>(0, 0), 3);
  EXPECT_EQ(frames.images[2].at<unsigned char>(0, 0), 2);
  EXPECT_EQ(static_cast<ScriptedCamera&>(*cameras[0]).grabs, 1);
  EXPECT_EQ(static_cast<ScriptedCamera&>(*cameras[1]).grabs, 3);
}

TEST(CaptureAll, GivesUpNamingTheCameraAfterTheLastRetrigger) {
  CameraSources cameras;
  cameras.push_back(std::make_unique<ScriptedCamera>("left", std::set<int>{}));
  cameras.push_back(std::make_unique<ScriptedCamera>("front", std::set<int>{0, 1, 2}));
  Trigger trigger;
  CaptureOptions options;
  options.max_retriggers = 2;
  try {
    CaptureAll(cameras, {FrameKind::kCapture, 7}, std::ref(trigger), options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_THAT(e.message(), HasSubstr("camera front dropped 3 frames in a row (step 7)"));
  }
  EXPECT_EQ(trigger.count, 3u);
}

TEST(DroppedFrames, DropsTheSameFramesForTheSameSeedAtTheRate) {
  auto count_drops = [](std::uint64_t seed) {
    std::unique_ptr<CameraSource> camera =
        WithDroppedFrames(std::make_unique<ScriptedCamera>("left", std::set<int>{}), 0.2, seed);
    std::vector<int> dropped;
    for (int i = 0; i < 2000; ++i) {
      if (camera->Grab({FrameKind::kCapture, i, 0, 0, 1}).empty()) dropped.push_back(i);
    }
    return dropped;
  };
  const std::vector<int> a = count_drops(1), b = count_drops(1), c = count_drops(2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NEAR(a.size() / 2000.0, 0.2, 0.03);  // binomial sigma 0.009
  EXPECT_THROW(WithDroppedFrames(nullptr, 1.0, 1), Error);
}

TEST(FolderCamera, ReplaysImagesInNameOrderByIndex) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "left");
  for (int i = 0; i < 3; ++i) {
    cv::imwrite((dir / "left" / ("img_" + std::to_string(i) + ".png")).string(),
                cv::Mat(5, 6, CV_8UC1, cv::Scalar(10 * i)));
  }
  std::unique_ptr<CameraSource> camera = MakeImageListCamera("left", dir / "left");
  EXPECT_EQ(camera->Name(), "left");
  const cv::Mat second = camera->Grab({FrameKind::kCalibration, 1});
  ASSERT_EQ(second.size(), cv::Size(6, 5));
  EXPECT_EQ(second.at<unsigned char>(0, 0), 10);
  try {
    camera->Grab({FrameKind::kCapture, 3});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(e.where().field, "left");
  }
  std::filesystem::create_directories(dir / "empty");
  EXPECT_THROW(MakeImageListCamera("empty", dir / "empty"), Error);
}

TEST(OpenCvCamera, AMissingDeviceIsAnIoErrorNamingIt) {
  OpenCvCameraOptions options;
  options.name = "left";
  options.device = "/nonexistent/video9";
  try {
    OpenOpenCvCamera(options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_EQ(e.where().file, "/nonexistent/video9");
  }
}

}  // namespace
}  // namespace hoikit
