// Connecting and choosing cameras: auto-detection among ports, the camera
// specifications, and a replayed session acquired again to the same images.
#include "hoikit/pipeline/acquire_setup.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hoikit/pipeline/acquire_auto_stage.h"
#include "hoikit/pipeline/acquire_test_rig.h"
#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::FakeBoxDevice;
using testing::FakeBoxOptions;

TEST(DetectDevice, KeepsThePortThatAnswersAsAHoikitBox) {
  FakeBoxOptions other;
  other.identity = "other-box";
  FakeBoxDevice stranger(other);
  FakeBoxOptions ours;
  ours.serial = "FAKE-0042";
  FakeBoxDevice box(ours);
  std::unique_ptr<DeviceClient> client =
      DetectDevice({"/nonexistent/ttyACM9", stranger.port(), box.port()},
                   testing::FastClientOptions());
  EXPECT_EQ(client->identity().serial, "FAKE-0042");
  EXPECT_EQ(client->port_name(), box.port());
}

TEST(DetectDevice, ListsEveryPortItTriedAndWhy) {
  FakeBoxOptions other;
  other.identity = "other-box";
  FakeBoxDevice stranger(other);
  const std::string message = testing::ErrorMessage(
      [&] { DetectDevice({"/nonexistent/ttyACM9", stranger.port()}, testing::FastClientOptions()); },
      ErrorKind::kIo);
  EXPECT_THAT(message, HasSubstr("/nonexistent/ttyACM9 (cannot open the serial port"));
  EXPECT_THAT(message, HasSubstr(stranger.port() + " (not a hoikit acquisition box"));
  EXPECT_THAT(testing::ErrorMessage([] { DetectDevice({}, {}); }, ErrorKind::kIo),
              HasSubstr("no serial port found"));
}

TEST(MakeCameras, RefusesMalformedSpecifications) {
  CameraSetupOptions options;
  options.spec = "webcam";
  EXPECT_THAT(testing::ErrorMessage([&] { MakeCameras(options); }, ErrorKind::kUsage),
              HasSubstr("--cameras webcam: not a camera specification"));
  options.spec = "v4l2:0,1";
  EXPECT_THAT(testing::ErrorMessage([&] { MakeCameras(options); }, ErrorKind::kUsage),
              HasSubstr("needs --template DIR"));
}

TEST(MakeCameras, TheVirtualCamerasNeedStepsThatDivideTheRevolution) {
  CameraSetupOptions options;
  options.sim = testing::SmallBoxOptions(7, 1);
  const CameraSetup setup = MakeCameras(options);
  DeviceIdentity box;
  box.steps_per_rev = 3200;
  EXPECT_THAT(testing::ErrorMessage([&] { CheckCamerasFitDevice(setup, box, 7); },
                                    ErrorKind::kUsage),
              HasSubstr("--steps 7 does not divide the box's 3200"));
  box.steps_per_rev = 700;
  CheckCamerasFitDevice(setup, box, 7);
}

TEST(MakeCameras, AReplayedSessionIsAcquiredAgainToTheSameImagesAndTruth) {
  testing::TempDir dir;
  WriteBoxSession(dir / "sim", testing::SmallBoxOptions(4, 1));
  CameraSetupOptions options;
  options.spec = "folder:" + (dir / "sim").string();
  CameraSetup setup = MakeCameras(options);
  ASSERT_EQ(setup.cameras.size(), 4u);
  EXPECT_EQ(setup.replay_steps, 4);
  FakeBoxOptions fake;
  fake.time_scale = 0;
  FakeBoxDevice box(fake);
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(box);
  AutoAcquireOptions auto_options;
  auto_options.steps = 4;
  const AcquireSummary s =
      hoikit::AcquireAuto(dir / "again", *client, setup.cameras, setup.files, auto_options);
  EXPECT_TRUE(s.complete);
  for (const char* part : {"capture/step_001", "capture/step_003", "ground_truth/rig.yaml",
                           "markers"}) {
    EXPECT_THAT(testing::DifferentFiles(dir / "sim", dir / "again", part), ::testing::IsEmpty());
  }
  EXPECT_TRUE(ReadSessionSpec(SessionLayout(dir / "again").SessionYaml()).synthetic);
}

}  // namespace
}  // namespace hoikit
