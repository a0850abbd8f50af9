// The box and board-rig worlds written to a session folder read back, file by file,
// through hoikit's own readers (a file no reader covers fails the test), and a few
// values of each file agree with the world in memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>

#include "hoikit/io/base/png_file.h"
#include "hoikit/io/calibration/board_visibility_csv.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/physics/contact_forces_csv.h"
#include "hoikit/io/physics/forces_csv.h"
#include "hoikit/io/physics/mass_properties_truth_yaml.h"
#include "hoikit/io/physics/modular_object_yaml.h"
#include "hoikit/io/session/board_rig_folder.h"
#include "hoikit/io/session/session.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/pipeline/readback_rules.h"
#include "hoikit/pipeline/simulate_board_rig_stage.h"
#include "hoikit/pipeline/simulate_box_stage.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using testing::ReadbackRule;
using testing::ReadEveryFile;
using testing::TempDir;

using testing::kCameraNamePattern;
constexpr char kNnn[] = "[0-9]{3,}";

std::string P(std::initializer_list<std::string> parts) {
  std::string s;
  for (const std::string& p : parts) s += p;
  return s;
}

// A grey 8-bit image of the session's size.
std::function<void(const fs::path&)> ImageOf(int width, int height) {
  return [=](const fs::path& path) {
    const cv::Mat image = ReadPng(path);
    EXPECT_EQ(image.type(), CV_8UC1) << path;
    EXPECT_EQ(image.cols, width) << path;
    EXPECT_EQ(image.rows, height) << path;
  };
}

void ExpectSameCamera(const Camera& read, const Camera& truth) {
  EXPECT_EQ(read.model, truth.model);
  EXPECT_EQ(read.width, truth.width);
  EXPECT_EQ(read.params, truth.params);
}

TEST(SimulatedSessionsReadback, BoxSession) {
  TempDir dir;
  BoxSessionOptions options;
  options.world.seed = 3;
  options.world.steps = 2;
  options.world.lens.width = 480;
  options.world.lens.height = 270;
  options.calib.views = 3;
  WriteBoxSession(dir.path(), options);
  const BoxWorld world = MakeBoxWorld(options.world);
  const SessionLayout layout(dir.path());
  const int width = options.world.lens.width, height = options.world.lens.height;

  const std::vector<ReadbackRule> rules = {
      {"session.yaml",
       [&](const fs::path& p) {
         const SessionSpec spec = ReadSessionSpec(p);
         EXPECT_EQ(spec.cameras, world.rig.Names());
         EXPECT_EQ(spec.num_steps, 2);
         EXPECT_EQ(spec.calib_views, 3);
         EXPECT_TRUE(spec.synthetic);
       }},
      {"markers/box\\.csv",
       [&](const fs::path& p) {
         EXPECT_EQ(ReadMarkerMapCsv(p).Ids(), world.box_markers.Ids());
       }},
      {"markers/object\\.csv",
       [&](const fs::path& p) {
         EXPECT_EQ(ReadMarkerMapCsv(p).Ids(), world.object_markers.Ids());
       }},
      {"markers/fingertips\\.csv",
       [&](const fs::path& p) {
         EXPECT_EQ(ReadMarkerMapCsv(p).Parts(), world.fingertip_markers.Parts());
       }},
      {P({"calib/", kCameraNamePattern, "/", kNnn, "\\.png"}), ImageOf(width, height)},
      {P({"capture/step_", kNnn, "/", kCameraNamePattern, "\\.png"}), ImageOf(width, height)},
      {"capture/forces\\.csv",
       [&](const fs::path& p) {
         const ForceReadings forces = ReadForcesCsv(p);
         EXPECT_EQ(forces.fingers,
                   std::vector<std::string>(kFingerNames.begin(), kFingerNames.end()));
         ASSERT_EQ(forces.steps.size(), 2u);
         for (int k = 0; k < 2; ++k) {
           EXPECT_EQ(forces.steps[k].step, k);
           EXPECT_EQ(forces.steps[k].rotation_rad, world.rotation_rad[k]);
           EXPECT_EQ(forces.steps[k].force_n, world.forces[k].reading_n);
         }
       }},
      {P({"ground_truth/intrinsics/", kCameraNamePattern, "\\.yaml"}),
       [&](const fs::path& p) {
         const RigCamera* camera = world.rig.Find(p.stem().string());
         ASSERT_NE(camera, nullptr) << p;
         ExpectSameCamera(ReadIntrinsicsYaml(p).camera, camera->camera);
       }},
      {"ground_truth/rig\\.yaml",
       [&](const fs::path& p) {
         const RigFile rig = ReadRigYaml(p);
         EXPECT_EQ(rig.rig.Names(), world.rig.Names());
         EXPECT_NEAR(TranslationDistance(rig.rig.cameras[2].cam_from_rig,
                                         world.rig.cameras[2].cam_from_rig),
                     0.0, 1e-12);
       }},
      {"ground_truth/object_poses\\.yaml",
       [&](const fs::path& p) {
         const PoseSequence poses = ReadPosesYaml(p);
         ASSERT_NE(poses.Find(1), nullptr);
         EXPECT_NEAR(TranslationDistance(*poses.Find(1), world.box_from_object[1]), 0.0,
                     1e-12);
       }},
      {"ground_truth/fingertip_poses\\.yaml",
       [&](const fs::path& p) {
         const PoseSequence poses = ReadPosesYaml(p);
         ASSERT_NE(poses.Find(0, "pinky"), nullptr);
         EXPECT_NEAR(
             RotationDistance(*poses.Find(0, "pinky"), world.object_from_finger[0][3]),
             0.0, 1e-9);
       }},
      {"ground_truth/mass_properties\\.yaml",
       [&](const fs::path& p) {
         EXPECT_EQ(ReadMassPropertiesYaml(p).mass_kg, world.object.mass.mass_kg);
         const ModularObjectTruth truth = ReadModularObjectTruthYaml(p);
         EXPECT_EQ(truth.filled_cavities, world.object.filled);
         EXPECT_EQ(truth.mass.com_in_object, world.object.mass.com_in_object);
       }},
      {"object\\.yaml",
       [&](const fs::path& p) {
         const ModularObject& object = world.object;
         const MassProperties mass =
             ComputeModularObjectMass(ReadModularObjectYaml(p)).total;
         EXPECT_EQ(mass.mass_kg, object.mass.mass_kg);
         EXPECT_EQ(mass.com_in_object, object.mass.com_in_object);
         EXPECT_EQ(mass.inertia_about_com, object.mass.inertia_about_com);
       }},
      {"ground_truth/contact_forces\\.csv",
       [&](const fs::path& p) {
         const std::vector<ContactForceRow> rows = ReadContactForcesCsv(p);
         ASSERT_EQ(rows.size(), 8u);
         EXPECT_EQ(rows[5].finger, world.contacts[1][1].finger);
         EXPECT_EQ(rows[5].force_in_object, world.forces[1].force_in_object[1]);
       }},
      {P({"ground_truth/calib/", kCameraNamePattern, "/board_poses\\.yaml"}),
       [&](const fs::path& p) { EXPECT_EQ(ReadPosesYaml(p).poses.size(), 3u); }},
      {P({"ground_truth/calib/", kCameraNamePattern, "/", kNnn, "\\.csv"}),
       [&](const fs::path& p) {
         for (const BoardCornerPx& c : ReadBoardCornersCsv(p)) {
           EXPECT_GE(c.index, 0);
           EXPECT_LT(c.index, options.calib.board.NumCorners());
         }
       }},
      {P({"ground_truth/capture/step_", kNnn, "/", kCameraNamePattern, "\\.csv"}),
       [&](const fs::path& p) {
         for (const MarkerCornerPx& c : ReadMarkerCornersCsv(p)) {
           EXPECT_GE(c.pixel.x(), -0.5);
           EXPECT_LT(c.pixel.x(), width - 0.5);
         }
       }},
  };
  EXPECT_GT(ReadEveryFile(dir.path(), rules), 0);
}

TEST(SimulatedSessionsReadback, BoardRigSession) {
  TempDir dir;
  BoardRigSessionOptions options;
  options.world.seed = 2;
  options.world.cameras = 2;
  options.world.moments = 4;
  options.world.lens.width = 480;
  options.world.lens.height = 270;
  options.source = "readback test";
  WriteBoardRigSession(dir.path(), options);
  const BoardRigWorld world = MakeBoardRigWorld(options.world);
  const int width = options.world.lens.width, height = options.world.lens.height;

  const std::vector<ReadbackRule> rules = {
      {"board_rig\\.yaml",
       [&](const fs::path& p) {
         const BoardRigDescription d = ReadBoardRigDescription(p);
         EXPECT_EQ(d.cameras, world.rig.Names());
         EXPECT_EQ(d.seed, 2u);
         EXPECT_EQ(d.moments, 4);
         EXPECT_EQ(d.board.ToString(), options.world.board.board.ToString());
         EXPECT_EQ(d.source, "readback test");
       }},
      {P({"images/", kCameraNamePattern, "/", kNnn, "\\.png"}), ImageOf(width, height)},
      {"ground_truth/rig\\.yaml",
       [&](const fs::path& p) {
         const RigFile rig = ReadRigYaml(p);
         EXPECT_EQ(rig.frame, "ref");
         ExpectSameCamera(rig.rig.cameras[1].camera, world.rig.cameras[1].camera);
       }},
      {P({"ground_truth/intrinsics/", kCameraNamePattern, "\\.yaml"}),
       [&](const fs::path& p) {
         const RigCamera* camera = world.rig.Find(p.stem().string());
         ASSERT_NE(camera, nullptr) << p;
         ExpectSameCamera(ReadIntrinsicsYaml(p).camera, camera->camera);
       }},
      {"ground_truth/board_poses\\.yaml",
       [&](const fs::path& p) {
         const PoseSequence poses = ReadPosesYaml(p);
         ASSERT_NE(poses.Find(3), nullptr);
         EXPECT_NEAR(TranslationDistance(*poses.Find(3), world.moments[3].ref_from_board),
                     0.0, 1e-12);
       }},
      {P({"ground_truth/calib/", kCameraNamePattern, "/", kNnn, "\\.csv"}),
       [&](const fs::path& p) { EXPECT_FALSE(ReadBoardCornersCsv(p).empty()); }},
      {"ground_truth/visibility\\.csv",
       [&](const fs::path& p) {
         const std::vector<BoardVisibilityRow> rows = ReadBoardVisibilityCsv(p);
         ASSERT_EQ(rows.size(), 8u);
         for (const BoardVisibilityRow& r : rows) {
           const std::vector<std::string> names = world.rig.Names();
           const auto c = std::find(names.begin(), names.end(), r.camera) - names.begin();
           ASSERT_LT(c, static_cast<long>(names.size()));
           EXPECT_EQ(r.full_view, world.moments[r.moment].full_view[c]);
           // A corner file exists exactly when a corner is visible.
           EXPECT_EQ(
               fs::exists(BoardRigFolder(dir.path()).TrueCorners(r.camera, r.moment)),
               r.corners_visible > 0);
         }
       }},
  };
  EXPECT_GT(ReadEveryFile(dir.path(), rules), 0);
}

}  // namespace
}  // namespace hoikit
