// hoikit acquire auto against the fake box with the virtual cameras: the session it
// writes, every fault of docs/protocol.md "Reliability" (each step captured once, the
// same files as a fault-free run), interruption and resume, and the bad-input errors.
#include "hoikit/pipeline/acquire_auto_stage.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "hoikit/acquire/dropped_frames.h"
#include "hoikit/io/acquisition/capture_manifest.h"
#include "hoikit/io/acquisition/forces_raw_csv.h"
#include "hoikit/io/physics/forces_csv.h"
#include "hoikit/pipeline/acquire_test_rig.h"
#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::DifferentFiles;
using testing::FakeBoxDevice;
using testing::FakeBoxOptions;

class AcquireAuto : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir("acquire_auto");
    box_ = new std::shared_ptr<const VirtualBox>(
        std::make_shared<const VirtualBox>(testing::SmallBoxOptions()));
    FakeBoxDevice device(FastBox());
    DeviceClientOptions patient = testing::FastClientOptions();
    patient.timeout_s = 1.0;  // no retry on a loaded machine: the run is fault-free
    std::unique_ptr<DeviceClient> client = testing::ConnectTo(device, patient);
    reference_ = new AcquireSummary(Run(*client, Reference(), {}));
    reference_rot_ = device.Executed("ROT");
    reference_home_ = device.Executed("HOME");
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete box_;
    delete dir_;
  }

  static fs::path Reference() { return *dir_ / "reference"; }

  // The fake box at 50 times its real speed: the whole run in about a second.
  static FakeBoxOptions FastBox() {
    FakeBoxOptions fake;
    fake.time_scale = 0.02;
    return fake;
  }

  // Resumes `session` and expects it complete, with the reference run's files.
  static AcquireSummary ExpectResumesToReference(DeviceClient& client,
                                                 const fs::path& session) {
    AutoAcquireOptions resume;
    resume.resume = true;
    const AcquireSummary s = Run(client, session, resume);
    EXPECT_TRUE(s.complete);
    EXPECT_THAT(DifferFromReference(session), ::testing::IsEmpty());
    return s;
  }

  static AcquireSummary Run(DeviceClient& client, const fs::path& session,
                            AutoAcquireOptions options, double drop_rate = 0) {
    options.steps = 4;
    options.motion.max_velocity = 500;
    options.motion.accel = 5000;
    options.fsr_samples = 3;
    CameraSources cameras = MakeVirtualCameras(*box_);
    for (auto& c : cameras) c = WithDroppedFrames(std::move(c), drop_rate, 7);
    const std::shared_ptr<const VirtualBox> box = *box_;
    return hoikit::AcquireAuto(session, client, cameras,
                               [box](const SessionLayout& l, int v) { return box->WriteTruth(l, v); },
                               options);
  }

  // The step files (images, forces) that differ from the reference run's.
  static std::vector<std::string> DifferFromReference(const fs::path& session) {
    std::vector<std::string> different;
    for (const char* part : {"capture/step_000", "capture/step_001", "capture/step_002",
                             "capture/step_003", "capture/forces.csv",
                             "capture/forces_raw.csv", "session.yaml", "ground_truth",
                             "markers"}) {
      for (const std::string& f : DifferentFiles(Reference(), session, part)) {
        different.push_back(f);
      }
    }
    return different;
  }

  static testing::TempDir* dir_;
  static std::shared_ptr<const VirtualBox>* box_;
  static AcquireSummary* reference_;
  static int reference_rot_, reference_home_;
};

testing::TempDir* AcquireAuto::dir_ = nullptr;
std::shared_ptr<const VirtualBox>* AcquireAuto::box_ = nullptr;
AcquireSummary* AcquireAuto::reference_ = nullptr;
int AcquireAuto::reference_rot_ = 0;
int AcquireAuto::reference_home_ = 0;

TEST_F(AcquireAuto, WritesEveryStepOnceWithItsForces) {
  const AcquireSummary& s = *reference_;
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.steps_captured, 4);
  EXPECT_EQ(s.link.retries, 0);
  EXPECT_EQ(s.retriggers, 0);
  EXPECT_EQ(reference_rot_, 3);   // steps 1-3, one motion each
  EXPECT_EQ(reference_home_, 2);  // first and last

  const SessionLayout layout(Reference());
  EXPECT_EQ(layout.ListSteps(), (std::vector<int>{0, 1, 2, 3}));
  for (const int k : layout.ListSteps()) {
    for (const char* cam : {"left", "right", "top", "front"}) {
      EXPECT_TRUE(fs::exists(layout.CaptureImage(k, cam))) << k << " " << cam;
    }
  }
  const CaptureManifest manifest = ReadCaptureManifest(layout.CaptureDir() / "manifest.jsonl");
  ASSERT_EQ(manifest.steps.size(), 4u);
  const ForceReadings forces = ReadForcesCsv(layout.Forces());
  const RawForceReadings raw = ReadRawForcesCsv(layout.CaptureDir() / "forces_raw.csv");
  ASSERT_EQ(forces.steps.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const std::int64_t position = 800 * k;  // 3200 / 4
    EXPECT_EQ(manifest.steps[k].position, position);
    EXPECT_DOUBLE_EQ(forces.steps[k].rotation_rad, k * std::numbers::pi / 2);
    for (int f = 0; f < 4; ++f) {
      EXPECT_NEAR(forces.steps[k].force_n[f], FakeBoxDevice::NewtonsAt(position, f), 1e-9);
      EXPECT_NEAR(raw.steps[k].raw_counts[f], FakeBoxDevice::RawAt(position, f), 1e-9);
    }
  }
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  EXPECT_EQ(spec.num_steps, 4);
  EXPECT_TRUE(spec.synthetic);
  EXPECT_TRUE(fs::exists(layout.GroundTruth().ObjectPoses()));
  EXPECT_TRUE(fs::exists(layout.BoxMarkers()));
}

TEST_F(AcquireAuto, TheVirtualCamerasSeeWhatTheBoxSimulationRenders) {
  // The same world, seed and steps written by `hoikit simulate box`: the same images.
  testing::TempDir dir;
  BoxSessionOptions options = testing::SmallBoxOptions();
  WriteBoxSession(dir.path(), options);
  EXPECT_THAT(DifferentFiles(Reference(), dir.path(), "capture/step_002"), ::testing::IsEmpty());
  EXPECT_THAT(DifferentFiles(Reference(), dir.path(), "ground_truth/object_poses.yaml"),
              ::testing::IsEmpty());
}

TEST_F(AcquireAuto, FaultsAreRetriedAndEveryStepCapturedOnce) {
  testing::TempDir dir;
  FakeBoxOptions fake = FastBox();
  fake.garble_rate = 0.1;  // of the ~40 replies
  fake.drop_rate = 0.05;
  fake.link = dir / "box";
  FakeBoxDevice device(fake);
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  device.DisconnectAfter(25, 0.1);
  const AcquireSummary s = Run(*client, dir / "s", {}, 0.15);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.steps_captured, 4);
  EXPECT_GT(s.link.retries, 0);
  EXPECT_GT(s.link.garbled, 0) << s.BriefReport() << " requests " << s.link.requests;
  EXPECT_EQ(s.link.reconnects, 1);
  EXPECT_GT(s.retriggers, 0);
  EXPECT_EQ(ReadCaptureManifest(dir / "s" / "capture" / "manifest.jsonl").steps.size(), 4u);
  EXPECT_THAT(DifferFromReference(dir / "s"), ::testing::IsEmpty());
}

TEST_F(AcquireAuto, ARebootDuringAStepRepeatsItFromHome) {
  testing::TempDir dir;
  FakeBoxOptions fake = FastBox();
  fake.reboot_on_disconnect = true;
  fake.link = dir / "box";
  FakeBoxDevice device(fake);
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  // The box reboots after step 1's trigger (the second TRIG).
  device.DisconnectAfter(2, 0.1, "TRIG");
  const AcquireSummary s = Run(*client, dir / "s", {});
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.link.reconnects, 1);
  EXPECT_EQ(s.steps_repeated, 1);
  EXPECT_GE(s.motion.homings, 3);
  EXPECT_THAT(DifferFromReference(dir / "s"), ::testing::IsEmpty());
}

TEST_F(AcquireAuto, AStallIsRecoveredFromHome) {
  testing::TempDir dir;
  FakeBoxDevice device(FastBox());
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  device.StallNextMotion();
  const AcquireSummary s = Run(*client, dir / "s", {});
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.motion.stalls, 1);
  EXPECT_EQ(s.motion.recoveries, 1);
  EXPECT_THAT(DifferFromReference(dir / "s"), ::testing::IsEmpty());
}

TEST_F(AcquireAuto, AnInterruptedAcquisitionResumesToTheSameFiles) {
  testing::TempDir dir;
  FakeBoxDevice device(FastBox());
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  AutoAcquireOptions first;
  int steps_done = 0;
  first.on_progress = [&](const AcquireProgress& p) {
    steps_done += p.event == AcquireProgress::Event::kStepDone;
  };
  first.stop_requested = [&] { return steps_done == 2; };  // Ctrl-C after step 1
  const AcquireSummary a = Run(*client, dir / "s", first);
  EXPECT_TRUE(a.interrupted);
  EXPECT_FALSE(a.complete);
  EXPECT_EQ(a.steps_captured, 2);

  // What a crash in the middle of step 2 leaves: a partial folder, and a step folder
  // renamed into place but not yet in the manifest.
  const SessionLayout layout(dir / "s");
  testing::WriteText(layout.CaptureDir() / ".step_002.partial" / "left.png", "torn");
  testing::WriteText(layout.StepDir(3) / "left.png", "stale");
  // And the temporary files of atomic writes killed before their rename.
  testing::WriteText(layout.CaptureDir() / "manifest.jsonl.tmpA1b2C3", "{\"step\": 2");
  testing::WriteText(layout.root / "session.yaml.tmpZz09yY", "num_");
  testing::WriteText(layout.GroundTruth().dir / "object_poses.yaml.tmpQ7w8E9", "");

  const AcquireSummary b = ExpectResumesToReference(*client, dir / "s");
  EXPECT_EQ(b.steps_resumed, 2);
  EXPECT_EQ(b.steps_captured, 2);
  EXPECT_FALSE(fs::exists(layout.CaptureDir() / ".step_002.partial"));
  for (const fs::path& file : FilesBelow(layout.root)) {
    EXPECT_THAT(file.string(), ::testing::Not(HasSubstr(".tmp"))) << "a half-written file";
  }
}

TEST_F(AcquireAuto, AFailedWriteKeepsTheCommittedStepsAndResumes) {
  // The disk fills up while step 2 is committed: its images are in place but the
  // manifest cannot be written (here: a folder in its place; a full disk leaves the
  // old manifest intact in the same way, core/atomic_file.h).
  testing::TempDir dir;
  FakeBoxDevice device(FastBox());
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  const SessionLayout layout(dir / "s");
  const fs::path manifest = layout.CaptureDir() / "manifest.jsonl";
  std::string committed;
  AutoAcquireOptions options;
  options.on_progress = [&](const AcquireProgress& p) {
    if (p.event != AcquireProgress::Event::kStepDone || p.step != 1) return;
    committed = testing::ReadText(manifest);
    fs::remove(manifest);
    fs::create_directory(manifest);
  };
  const std::string message =
      testing::ErrorMessage([&] { Run(*client, dir / "s", options); }, ErrorKind::kIo);
  EXPECT_THAT(message, HasSubstr("manifest.jsonl"));
  EXPECT_TRUE(fs::exists(layout.StepDir(2))) << "the failure came after step 2's images";
  EXPECT_EQ(ReadForcesCsv(layout.Forces()).steps.size(), 2u);

  fs::remove(manifest);  // space again: the manifest as the failed write left it
  testing::WriteText(manifest, committed);
  EXPECT_EQ(ReadCaptureManifest(manifest).steps.size(), 2u);
  const AcquireSummary s = ExpectResumesToReference(*client, dir / "s");
  EXPECT_EQ(s.steps_resumed, 2);
  EXPECT_EQ(s.steps_captured, 2);
}

TEST_F(AcquireAuto, ADeviceThatStopsAnsweringLeavesAResumableSession) {
  testing::TempDir dir;
  FakeBoxDevice device(FastBox());
  DeviceClientOptions client_options = testing::FastClientOptions();
  client_options.reconnect_s = 0.3;
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device, client_options);
  AutoAcquireOptions options;
  options.on_progress = [&](const AcquireProgress& p) {
    if (p.event == AcquireProgress::Event::kStepDone && p.step == 1) device.SetSilent(true);
  };
  const std::string message =
      testing::ErrorMessage([&] { Run(*client, dir / "s", options); }, ErrorKind::kIo);
  EXPECT_THAT(message, HasSubstr("stopped answering"));
  const CaptureManifest manifest =
      ReadCaptureManifest(dir / "s" / "capture" / "manifest.jsonl");
  EXPECT_EQ(manifest.steps.size(), 2u);
  EXPECT_EQ(ReadForcesCsv(SessionLayout(dir / "s").Forces()).steps.size(), 2u);

  device.SetSilent(false);
  std::unique_ptr<DeviceClient> again = testing::ConnectTo(device);
  ExpectResumesToReference(*again, dir / "s");
}

TEST_F(AcquireAuto, RefusesBadOptionsAndSessions) {
  testing::TempDir dir;
  FakeBoxOptions fake;
  fake.time_scale = 0;
  FakeBoxDevice device(fake);
  std::unique_ptr<DeviceClient> client = testing::ConnectTo(device);
  CameraSources cameras = MakeVirtualCameras(*box_);
  auto files = [](const SessionLayout&, int) { return SessionSpec(); };
  AutoAcquireOptions options;
  options.motion.max_velocity = 600;
  EXPECT_THAT(testing::ErrorMessage(
                  [&] { hoikit::AcquireAuto(dir / "x", *client, cameras, files, options); },
                  ErrorKind::kUsage),
              HasSubstr("--max-velocity = 600 steps/s is outside [1, 500]"));
  options.motion.max_velocity = 0;
  EXPECT_THAT(testing::ErrorMessage(
                  [&] { hoikit::AcquireAuto(dir / "x", *client, cameras, files, options); },
                  ErrorKind::kUsage),
              HasSubstr("--max-velocity = 0"));
  // The reference session is complete: a new acquisition into it is refused, and a
  // resume with other steps too.
  EXPECT_THAT(testing::ErrorMessage([&] { Run(*client, Reference(), {}); }, ErrorKind::kUsage),
              HasSubstr("already holds an acquisition"));
  AutoAcquireOptions resume;
  resume.resume = true;
  resume.steps = 8;
  EXPECT_THAT(testing::ErrorMessage(
                  [&] {
                    hoikit::AcquireAuto(Reference(), *client, cameras, files, resume);
                  },
                  ErrorKind::kUsage),
              HasSubstr("has --steps 4, not 8"));
  EXPECT_THAT(testing::ErrorMessage([&] { Run(*client, dir / "none", resume); },
                                    ErrorKind::kUsage),
              HasSubstr("nothing to resume"));
}

}  // namespace
}  // namespace hoikit
