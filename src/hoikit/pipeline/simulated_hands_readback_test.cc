// The multi-view and monocular hand worlds written to a session folder read back, file
// by file, through hoikit's own readers (a file no reader covers fails the test), and
// a few values of each file agree with the world in memory.
#include <gtest/gtest.h>

#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/hands/mesh_truth_jsonl.h"
#include "hoikit/io/hands/multiview_truth.h"
#include "hoikit/io/hands/sync_files.h"
#include "hoikit/io/ranging/hands_mono_files.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"
#include "hoikit/pipeline/readback_rules.h"
#include "hoikit/pipeline/simulate_hands_mono_stage.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using testing::ReadbackRule;
using testing::ReadEveryFile;
using testing::TempDir;

using testing::kCameraNamePattern;

// The capture of the camera named by the file's stem.
const CameraCapture& CaptureOf(const HandsMultiviewWorld& world, const fs::path& path) {
  for (std::size_t c = 0; c < world.cameras.size(); ++c) {
    if (world.rig.cameras[c].name == path.stem().string()) return world.cameras[c];
  }
  throw std::runtime_error("no camera named " + path.stem().string());
}

TEST(SimulatedSessionsReadback, HandsMultiviewSession) {
  for (const RigKind rig : {RigKind::kRing, RigKind::kBox}) {
    TempDir dir;
    HandsMultiviewSessionOptions options;
    options.world.seed = 5;
    options.world.rig = rig;
    options.world.num_cameras = 4;
    options.world.num_frames = 30;
    WriteHandsMultiviewSession(dir.path(), options);
    const HandsMultiviewWorld world = MakeHandsMultiviewWorld(options.world);

    const std::vector<ReadbackRule> rules = {
        {"rig\\.yaml",
         [&](const fs::path& p) {
           const RigFile file = ReadRigYaml(p);
           EXPECT_EQ(file.frame, "table");
           EXPECT_EQ(file.rig.Names(), world.rig.Names());
         }},
        {std::string("timestamps/") + kCameraNamePattern + "\\.csv",
         [&](const fs::path& p) {
           const FrameTimes times = ReadTimestampsCsv(p, p.stem().string());
           EXPECT_EQ(times.frames, CaptureOf(world, p).times.frames);
           EXPECT_EQ(times.t, CaptureOf(world, p).times.t);
         }},
        {"sync/events\\.csv",
         [&](const fs::path& p) { EXPECT_EQ(ReadEventsCsv(p), world.event_times); }},
        {std::string("keypoints/") + kCameraNamePattern + "\\.jsonl",
         [&](const fs::path& p) {
           const KeypointFile file = ReadKeypointsJsonl(p);
           EXPECT_TRUE(file.skipped.empty());
           const CameraCapture& capture = CaptureOf(world, p);
           ASSERT_EQ(file.frames.size(), capture.keypoints.size());
           for (std::size_t i = 0; i < file.frames.size(); ++i) {
             EXPECT_EQ(file.frames[i].frame, capture.keypoints[i].frame);
             EXPECT_EQ(file.frames[i].hands.size(), capture.keypoints[i].hands.size());
           }
         }},
        {"ground_truth/(keypoints3d\\.jsonl|cameras\\.csv|labels/[A-Za-z0-9_-]+\\.csv)",
         [&](const fs::path&) {
           const MultiviewTruth truth = ReadMultiviewTruth(dir.path());
           EXPECT_EQ(truth.camera_names, world.rig.Names());
           EXPECT_EQ(truth.true_time, world.true_time);
           ASSERT_EQ(truth.points.size(), world.truth.size());
           EXPECT_EQ(truth.points[7][1][8], world.truth[7][1][8]);
           const CameraTruth& camera = truth.cameras.at(world.rig.cameras[1].name);
           EXPECT_EQ(camera.offset_s, world.cameras[1].offset_s);
           EXPECT_EQ(camera.first_true_frame, world.cameras[1].first_true_frame);
           EXPECT_EQ(camera.labels.size(), world.cameras[1].labels.size());
           EXPECT_EQ(camera.labels.begin()->second, world.cameras[1].labels.front());
         }},
        {"ground_truth/hand_meshes\\.jsonl",
         [&](const fs::path&) {
           const MeshTruthFrames meshes = ReadMeshTruthJsonl(dir.path());
           ASSERT_EQ(meshes.size(), world.mesh_truth.size());
           const MeshHandTruth& right = *meshes[7][1];
           const HandMeshParameters& truth = world.mesh_truth[7][1];
           EXPECT_EQ(right.parameters.hand_pose, truth.hand_pose);
           EXPECT_EQ(right.parameters.shape, truth.shape);
           const PosedHandMesh posed =
               PoseHandMesh(*world.hand_models[1], HandPoseSpace{}, truth);
           EXPECT_LT((right.vertices - posed.vertices).cwiseAbs().maxCoeff(), 1e-7);
           // The world's keypoints are the model's.
           EXPECT_LT((posed.keypoints[8] - world.truth[7][1][8]).norm(), 1e-12);
         }},
    };
    EXPECT_GT(ReadEveryFile(dir.path(), rules), 0);
  }
}

TEST(SimulatedSessionsReadback, HandsMonoSession) {
  TempDir dir;
  HandsMonoSessionOptions options;
  options.world.seed = 4;
  options.world.subjects = 2;
  options.world.frames_per_sequence = 2;
  options.world.distances_cm = {30, 60};
  options.world.fit_subjects = 1;
  options.world.fit_frames = 20;
  options.world.calibration_frames = 12;
  WriteHandsMonoSession(dir.path(), options);
  const HandsMonoSession session = SimulateHandsMono(options.world);
  const RangingDataset expected = ToRangingDataset(session);

  // The labelled frames of one keypoint/truth file pair, as the data set holds them.
  const auto check_frames = [](const std::vector<LabelledFrame>& read,
                               const std::vector<LabelledFrame>& truth) {
    ASSERT_EQ(read.size(), truth.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
      EXPECT_EQ(read[i].distance, truth[i].distance);
      EXPECT_EQ(read[i].subject, truth[i].subject);
      EXPECT_EQ(read[i].palm_in_cam, truth[i].palm_in_cam);
      EXPECT_EQ(read[i].condition.distance_cm, truth[i].condition.distance_cm);
      EXPECT_EQ(read[i].detection.keypoints[0].pixel,
                truth[i].detection.keypoints[0].pixel);
    }
  };
  const std::vector<ReadbackRule> rules = {
      {"camera\\.yaml",
       [&](const fs::path& p) {
         EXPECT_EQ(ReadIntrinsicsYaml(p).camera.params, session.camera.params);
       }},
      {"keypoints/(test|fit|calibration_s[0-9]+)\\.jsonl",
       [&](const fs::path& p) {
         const KeypointFile file = ReadKeypointsJsonl(p);
         EXPECT_TRUE(file.skipped.empty());
         const std::string name = p.stem().string();
         std::size_t frames = name == "test"  ? session.test.size()
                              : name == "fit" ? session.fit.size()
                                              : 0;
         for (const HandsMonoSubject& s : session.subjects) {
           if (name == "calibration_s" + std::to_string(s.id))
             frames = s.calibration.size();
         }
         EXPECT_EQ(file.frames.size(), frames) << name;
       }},
      {"(session\\.json|ground_truth/(test|fit|calibration_s[0-9]+)\\.jsonl)",
       [&](const fs::path&) {
         const RangingDataset data = ReadHandsMonoDataset(dir.path());
         EXPECT_EQ(data.camera.params, expected.camera.params);
         EXPECT_EQ(data.calibration_distance, expected.calibration_distance);
         EXPECT_EQ(data.device.pitch, expected.device.pitch);
         check_frames(data.test, expected.test);
         check_frames(data.fit, expected.fit);
         ASSERT_EQ(data.calibration.size(), expected.calibration.size());
         for (std::size_t s = 0; s < data.calibration.size(); ++s) {
           EXPECT_EQ(data.calibration[s].size(), expected.calibration[s].size());
         }
       }},
  };
  EXPECT_GT(ReadEveryFile(dir.path(), rules), 0);
}

}  // namespace
}  // namespace hoikit
