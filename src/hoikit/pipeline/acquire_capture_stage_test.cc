// Calibration views, snapshots and video from the virtual cameras triggered by the
// fake box.
#include "hoikit/pipeline/acquire_capture_stage.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "hoikit/pipeline/acquire_test_rig.h"
#include "hoikit/pipeline/acquire_video.h"
#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::DifferentFiles;
using testing::FakeBoxDevice;

TEST(AcquireCalibration, WritesEveryViewOfEveryCameraAsTheBoxSimulationDoes) {
  testing::TempDir dir;
  const BoxSessionOptions options = testing::SmallBoxOptions(4, 2);
  auto box = std::make_shared<const VirtualBox>(options);
  FakeBoxDevice device;
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  CameraSources cameras = MakeVirtualCameras(box);
  auto files = [box](const SessionLayout& l, int v) { return box->WriteTruth(l, v); };
  CalibCaptureOptions calib;
  calib.views = 2;
  const CalibCaptureSummary s = AcquireCalibration(dir / "s", *client, cameras, files, calib);
  EXPECT_EQ(s.views, 2);
  EXPECT_EQ(s.images, 8);
  EXPECT_EQ(device.triggers(), 2);
  EXPECT_EQ(ReadSessionSpec(SessionLayout(dir / "s").SessionYaml()).calib_views, 2);

  WriteBoxSession(dir / "sim", options);
  for (const char* part : {"calib", "ground_truth/calib/left/board_poses.yaml",
                           "ground_truth/calib/front/board_poses.yaml",
                           "ground_truth/rig.yaml"}) {
    EXPECT_THAT(DifferentFiles(dir / "s", dir / "sim", part), ::testing::IsEmpty()) << part;
  }
  // A second capture into the same session is refused unless replacing.
  EXPECT_THAT(testing::ErrorMessage(
                  [&] { AcquireCalibration(dir / "s", *client, cameras, files, calib); },
                  ErrorKind::kUsage),
              HasSubstr("already has calibration images of camera left"));
  calib.replace = true;
  EXPECT_EQ(AcquireCalibration(dir / "s", *client, cameras, files, calib).views, 2);
}

TEST(AcquireSnapshot, WritesOneImagePerCameraIntoTheNextFolder) {
  testing::TempDir dir;
  auto box = std::make_shared<const VirtualBox>(testing::SmallBoxOptions(4, 1));
  FakeBoxDevice device;
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  CameraSources cameras = MakeVirtualCameras(box);
  const SnapshotSummary a = AcquireSnapshot(dir.path(), *client, cameras);
  const SnapshotSummary b = AcquireSnapshot(dir.path(), *client, cameras);
  EXPECT_EQ(a.folder, dir / "snapshots" / "snap_000");
  EXPECT_EQ(b.folder, dir / "snapshots" / "snap_001");
  EXPECT_TRUE(fs::exists(b.folder / "front.png"));
  EXPECT_EQ(a.images, 4);
}

TEST(VideoRecorder, RecordsTriggeredFramesWithTheBoxClock) {
  testing::TempDir dir;
  auto box = std::make_shared<const VirtualBox>(testing::SmallBoxOptions(4, 1));
  FakeBoxDevice device;
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  CameraSources cameras = MakeVirtualCameras(box);
  VideoOptions options;
  options.fps = 10;
  // Until the box has fired two triggers, however long a loaded machine takes to
  // render them (no clock in the test).
  VideoRecorder recorder(dir.path(), *client, cameras, options);
  recorder.Start();
  for (int i = 0; i < 3000 && device.triggers() < 2 && recorder.running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const VideoSummary s = recorder.Stop();
  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_GE(s.triggers, 2);
  EXPECT_EQ(s.frames, 4 * s.triggers);
  EXPECT_EQ(device.triggers(), s.triggers);
  const std::string table = testing::ReadText(s.folder / "timestamps" / "top.csv");
  EXPECT_THAT(table, HasSubstr("frame,timestamp\n"));
  EXPECT_TRUE(fs::exists(s.folder / "top" / "000001.png"));
}

}  // namespace
}  // namespace hoikit
