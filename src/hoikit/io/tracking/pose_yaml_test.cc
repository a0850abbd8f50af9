#include "hoikit/io/tracking/pose_yaml.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>
#include <random>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ExpectSamePose;

using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

Rigid3d RandomPose(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Rigid3d(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized(),
                 Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.1);
}

TEST(PosesYaml, SingleBodyRoundTripWithMissingSteps) {
  TempDir dir;
  std::mt19937_64 rng(3);
  PoseSequence seq;
  seq.transform = "box_from_object";
  seq.num_steps = 20;
  for (int step = 0; step < 20; ++step) {
    if (step != 7) seq.Set(step, RandomPose(rng));  // step 7 not tracked
  }
  WritePosesYaml(dir / "object_poses.yaml", seq);
  const std::string text = ReadText(dir / "object_poses.yaml");
  EXPECT_NE(text.find("step_000: !!opencv-matrix"), std::string::npos);
  EXPECT_EQ(text.find("step_007"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);

  const PoseSequence read = ReadPosesYaml(dir / "object_poses.yaml");
  EXPECT_EQ(read.transform, "box_from_object");
  EXPECT_EQ(read.num_steps, 20);
  EXPECT_TRUE(read.parts.empty());
  EXPECT_EQ(read.poses.size(), 19u);
  EXPECT_EQ(read.Find(7), nullptr);
  for (int step = 0; step < 20; ++step) {
    if (step == 7) continue;
    ASSERT_NE(read.Find(step), nullptr);
    ExpectSamePose(*read.Find(step), *seq.Find(step));
  }
}

TEST(PosesYaml, PlainFileStorageReadsTheMatrices) {
  TempDir dir;
  std::mt19937_64 rng(5);
  PoseSequence seq;
  seq.num_steps = 2;
  seq.Set(0, RandomPose(rng));
  seq.Set(1, RandomPose(rng));
  WritePosesYaml(dir / "p.yaml", seq);
  cv::FileStorage fs((dir / "p.yaml").string(), cv::FileStorage::READ);
  cv::Mat m;
  fs["step_001"] >> m;
  ASSERT_EQ(m.rows, 4);
  const Eigen::Matrix4d expected = seq.Find(1)->ToMatrix4();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(m.at<double>(r, c), expected(r, c));
  }
}

TEST(PosesYaml, PartsPerStepRoundTrip) {
  TempDir dir;
  std::mt19937_64 rng(4);
  PoseSequence seq;
  seq.transform = "object_from_finger";
  seq.num_steps = 3;
  seq.parts = {"thumb", "index", "middle", "pinky"};
  for (int step = 0; step < 3; ++step) {
    for (const std::string& part : seq.parts) {
      if (!(step == 1 && part == "middle")) seq.Set(step, part, RandomPose(rng));
    }
  }
  WritePosesYaml(dir / "fingertip_poses.yaml", seq);
  const PoseSequence read = ReadPosesYaml(dir / "fingertip_poses.yaml");
  EXPECT_EQ(read.transform, "object_from_finger");
  EXPECT_EQ(read.parts, seq.parts);
  EXPECT_EQ(read.poses.size(), 11u);
  EXPECT_EQ(read.Find(1, "middle"), nullptr);
  for (const auto& [key, pose] : seq.poses) {
    ASSERT_NE(read.Find(key.first, key.second), nullptr);
    ExpectSamePose(*read.Find(key.first, key.second), pose);
  }
  cv::FileStorage fs((dir / "fingertip_poses.yaml").string(), cv::FileStorage::READ);
  cv::Mat m;
  fs["step_002"]["pinky"] >> m;
  EXPECT_EQ(m.rows, 4);
}

TEST(PosesYaml, QualityRoundTripAndValidation) {
  TempDir dir;
  std::mt19937_64 rng(6);
  PoseSequence single;
  single.num_steps = 3;
  single.Set(0, RandomPose(rng));
  single.Set(2, RandomPose(rng));
  single.quality[{2, ""}] = {1, 3, 0.25 / 3.0};  // single-view
  WritePosesYaml(dir / "s.yaml", single);
  PoseSequence read = ReadPosesYaml(dir / "s.yaml");
  EXPECT_EQ(read.FindQuality(0), nullptr);
  ASSERT_NE(read.FindQuality(2), nullptr);
  EXPECT_EQ(read.FindQuality(2)->num_cameras, 1);
  EXPECT_EQ(read.FindQuality(2)->num_markers, 3);
  EXPECT_EQ(read.FindQuality(2)->reproj_rms_px, 0.25 / 3.0);

  PoseSequence parts;
  parts.transform = "object_from_finger";
  parts.num_steps = 2;
  parts.parts = {"thumb", "index"};
  parts.Set(1, "index", RandomPose(rng));
  parts.Set(1, "thumb", RandomPose(rng));
  parts.quality[{1, "thumb"}] = {2, 5, 0.4, 0.25, 0.125};  // with 1-sigma figures
  WritePosesYaml(dir / "p.yaml", parts);
  read = ReadPosesYaml(dir / "p.yaml");
  ASSERT_NE(read.FindQuality(1, "thumb"), nullptr);
  EXPECT_EQ(read.FindQuality(1, "thumb")->num_markers, 5);
  EXPECT_EQ(read.FindQuality(1, "thumb")->rot_sigma_deg, 0.25);
  EXPECT_EQ(read.FindQuality(1, "thumb")->trans_sigma_mm, 0.125);
  EXPECT_LT(ReadPosesYaml(dir / "s.yaml").FindQuality(2)->rot_sigma_deg, 0.0);  // none
  EXPECT_EQ(read.FindQuality(1, "index"), nullptr);

  parts.quality[{0, "thumb"}] = {1, 1, 0.1};
  EXPECT_EQ(
      ErrorMessage([&] { WritePosesYaml(dir / "p.yaml", parts); }, ErrorKind::kInternal),
      (dir / "p.yaml").string() + ": quality.step_000.thumb: quality without a pose");
}

TEST(PosesYaml, NeverWritesNaN) {
  TempDir dir;
  PoseSequence seq;
  seq.num_steps = 2;
  seq.Set(0, Rigid3d());
  Rigid3d bad;
  bad.translation.x() = std::numeric_limits<double>::quiet_NaN();
  seq.Set(1, bad);
  const auto path = dir / "p.yaml";
  EXPECT_EQ(ErrorMessage([&] { WritePosesYaml(path, seq); }, ErrorKind::kInternal),
            path.string() +
                ": step_001: refusing to write a pose that is not finite or not "
                "a unit quaternion");
  EXPECT_FALSE(std::filesystem::exists(path));

  seq.Set(1, Rigid3d());
  seq.Set(2, Rigid3d());
  EXPECT_EQ(ErrorMessage([&] { WritePosesYaml(path, seq); }, ErrorKind::kInternal),
            path.string() + ": step_002: step outside 0..1");
}

TEST(PosesYaml, BadFilesNameFileAndKey) {
  TempDir dir;
  const auto path = dir / "p.yaml";
  const std::string p = path.string();
  const std::string head = "%YAML:1.0\n---\ntransform: box_from_object\nnum_steps: 2\n";
  const auto matrix = [](const std::string& data) {
    return " !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n   data: [ " + data +
           " ]\n";
  };
  const std::string identity =
      "1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.";

  WriteText(path,
            head + "step_000:" + matrix(identity) + "step_001:" +
                matrix("1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 1., 1."));
  EXPECT_EQ(ErrorMessage([&] { ReadPosesYaml(path); }),
            p + ": step_001: the last row of a rigid transform must be 0 0 0 1");

  WriteText(path, head + "step_000:" + matrix(identity) + "step_005:" + matrix(identity));
  EXPECT_EQ(ErrorMessage([&] { ReadPosesYaml(path); }),
            p + ": step_005: step beyond num_steps = 2");

  WriteText(path, head + "step_1:" + matrix(identity));
  EXPECT_NE(
      ErrorMessage([&] { ReadPosesYaml(path); }).find(p + ": step_1: expected step_NNN"),
      std::string::npos);

  WriteText(path, head + "parts: [ thumb ]\nstep_000:\n  index:" + matrix(identity));
  EXPECT_EQ(ErrorMessage([&] { ReadPosesYaml(path); }),
            p + ": step_000.index: part is not listed in parts");

  WriteText(path, head + "step_000:" +
                      matrix("1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., "
                             ".Inf, 0., 0., 0., 1."));
  EXPECT_EQ(ErrorMessage([&] { ReadPosesYaml(path); }),
            p + ": step_000.data: value 11 (row 2, column 3) is not finite");
}

}  // namespace
}  // namespace hoikit
