// The track stage on a small rendered session (3 steps, 960x540), tracked with the
// ground-truth rig: outputs, missing, empty and wrongly sized images, a session without
// images, and bad fingertip maps.
#include "hoikit/pipeline/track_stage.h"

#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <opencv2/imgcodecs.hpp>

#include "hoikit/core/angles.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/io/tracking/contacts_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/pipeline/simulate_box_stage.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;


class TrackStageTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = new testing::TempDir("track_stage_session");
    BoxSessionOptions options;
    options.world.steps = 3;
    options.world.lens.width = 960;
    options.world.lens.height = 540;
    options.calib.views = 1;
    options.source = "track_stage_test";
    WriteBoxSession(source_->path(), options);
  }
  static void TearDownTestSuite() { delete source_; }
  void SetUp() override { fs::copy(source_->path(), dir_, fs::copy_options::recursive); }

  TrackStageSummary Track(bool region_search = true) {
    TrackStageOptions options;
    options.rig = SessionLayout(dir_).GroundTruth().Rig();
    options.region_search.enabled = region_search;
    return TrackSession(dir_, options);
  }

  static testing::TempDir* source_;
  const testing::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

testing::TempDir* TrackStageTest::source_ = nullptr;

TEST_F(TrackStageTest, TracksEveryStepAndWritesTheResults) {
  const TrackStageSummary summary = Track();
  EXPECT_EQ(summary.steps_total, 3);
  EXPECT_EQ(summary.result.ObjectStepsTracked(), 3);
  EXPECT_TRUE(summary.missing_images.empty());
  const SessionLayout layout(dir_);
  const PoseSequence truth = ReadPosesYaml(layout.GroundTruth().ObjectPoses());
  const PoseSequence poses = ReadPosesYaml(layout.Results().ObjectPoses());
  for (int step = 0; step < 3; ++step) {
    ASSERT_NE(poses.Find(step), nullptr);
    EXPECT_LT(RotationDistance(*poses.Find(step), *truth.Find(step)) * kDegreesPerRadian, 0.5);
    EXPECT_LT(TranslationDistance(*poses.Find(step), *truth.Find(step)), 2e-3);
    ASSERT_NE(poses.FindQuality(step), nullptr);
    EXPECT_GE(poses.FindQuality(step)->num_cameras, 1);
    // The pose's own 1-sigma is there and the error (true rig) is within a few.
    const PoseQuality& q = *poses.FindQuality(step);
    EXPECT_GT(q.rot_sigma_deg, 0.0);
    EXPECT_GT(q.trans_sigma_mm, 0.0);
    EXPECT_LT(RotationDistance(*poses.Find(step), *truth.Find(step)) * kDegreesPerRadian,
              4.0 * q.rot_sigma_deg + 0.01);
  }
  EXPECT_EQ(ReadPosesYaml(layout.Results().FingertipPoses()).parts.size(), 4u);
  EXPECT_TRUE(fs::exists(layout.Scene()));
  EXPECT_TRUE(fs::exists(layout.Results().dir / "meshes" / "object.ply"));
  EXPECT_TRUE(fs::exists(layout.Results().dir / "meshes" / "thumb.ply"));
  EXPECT_TRUE(fs::exists(layout.Results().dir / "track_summary.json"));
  EXPECT_EQ(ReadContactsCsv(layout.Results().Contacts()).size(), summary.contacts.size());
  ASSERT_EQ(summary.tables.size(), 5u);
  EXPECT_GT(summary.tables[0].overall().num_markers, 0);
}

// The edge-refined corners against the true ones on the rendered images, with
// cornerSubPix for comparison: markers whose corners are all visible, median error.
TEST_F(TrackStageTest, EdgeRefinedCornersMatchTheTrueCorners) {
  const SessionLayout layout(dir_);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  const Rig rig = ReadRigYaml(layout.GroundTruth().Rig()).rig;
  std::vector<double> edges, subpix;
  for (int step = 0; step < spec.num_steps; ++step) {
    for (const RigCamera& camera : rig.cameras) {
      const CsvTable table = CsvTable::Read(layout.GroundTruth().dir / "capture" /
                                            StepName(step) / (camera.name + ".csv"));
      std::map<int, std::map<int, Eigen::Vector2d>> truth;
      for (std::size_t r = 0; r < table.num_rows(); ++r) {
        truth[table.Int(r, "id")][table.Int(r, "corner")] =
            Eigen::Vector2d(table.Double(r, "x"), table.Double(r, "y"));
      }
      const cv::Mat gray = cv::imread(layout.CaptureImage(step, camera.name).string(),
                                      cv::IMREAD_GRAYSCALE);
      ArucoDetectionOptions options;
      options.dictionary = spec.aruco_dictionary;
      for (const bool use_edges : {true, false}) {
        options.refinement =
            use_edges ? CornerRefinement::kEdges : CornerRefinement::kSubpix;
        for (const MarkerDetection& d :
             DetectArucoMarkers(gray, options, &camera.camera)) {
          const auto it = truth.find(d.id);
          if (it == truth.end() || it->second.size() != 4) continue;
          for (int k = 0; k < 4; ++k) {
            (use_edges ? edges : subpix)
                .push_back((d.corners_px[k] - it->second[k]).norm());
          }
        }
      }
    }
  }
  ASSERT_GT(edges.size(), 100u);
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(edges), 0.1);
  EXPECT_LT(median(edges), median(subpix));
}

// The region search (after each camera's first step) finds the object's and the
// fingertips' markers at the corners the whole-image search finds: the same poses.
TEST_F(TrackStageTest, TheRegionSearchGivesTheWholeImageSearchsPoses) {
  const TrackStageSummary region = Track(true);
  const TrackStageSummary whole = Track(false);
  EXPECT_EQ(whole.whole_image_searches, 12);
  EXPECT_LT(region.whole_image_searches, 12);
  EXPECT_GE(region.whole_image_searches, 4);  // each camera's first step
  EXPECT_LT(region.detections, whole.detections);  // most box markers never searched
  ASSERT_EQ(region.result.steps.size(), whole.result.steps.size());
  for (std::size_t s = 0; s < region.result.steps.size(); ++s) {
    const StepTrack& a = region.result.steps[s];
    const StepTrack& b = whole.result.steps[s];
    ASSERT_TRUE(a.object.ok && b.object.ok) << "step " << s;
    EXPECT_LT(RotationDistance(a.object.ref_from_body, b.object.ref_from_body), 1e-9);
    EXPECT_LT(TranslationDistance(a.object.ref_from_body, b.object.ref_from_body), 1e-9);
    for (std::size_t f = 0; f < a.fingers.size(); ++f) {
      ASSERT_EQ(a.fingers[f].ok, b.fingers[f].ok) << "step " << s << " finger " << f;
      if (!a.fingers[f].ok) continue;
      EXPECT_LT(RotationDistance(a.fingers[f].ref_from_body, b.fingers[f].ref_from_body),
                1e-9);
    }
  }
}

TEST_F(TrackStageTest, AMissingImageIsTrackedFromTheOtherCameras) {
  const SessionLayout layout(dir_);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  const fs::path gone = layout.CaptureImage(1, spec.cameras[0]);
  fs::remove(gone);
  const TrackStageSummary summary = Track();
  ASSERT_EQ(summary.missing_images.size(), 1u);
  EXPECT_EQ(summary.missing_images[0], gone.string());
  EXPECT_EQ(summary.result.steps[1].missing_cameras,
            std::vector<std::string>{spec.cameras[0]});
  EXPECT_TRUE(summary.result.steps[1].object.ok);
}

TEST_F(TrackStageTest, RefusesAFingertipMapWithDuplicateIds) {
  const SessionLayout layout(dir_);
  std::ifstream in(layout.FingertipMarkers());
  ASSERT_TRUE(in.good()) << layout.FingertipMarkers();
  std::string header, first, rest, line;
  while (std::getline(in, header) && (header.empty() || header[0] == '#')) {
  }
  ASSERT_FALSE(header.empty()) << "no header in " << layout.FingertipMarkers();
  std::getline(in, first);
  while (std::getline(in, line)) rest += line + "\n";
  in.close();
  // The second row takes the first row's id.
  const std::string id = first.substr(
      first.find(',') + 1, first.find(',', first.find(',') + 1) - first.find(',') - 1);
  std::string second = rest.substr(0, rest.find('\n'));
  const auto c1 = second.find(','), c2 = second.find(',', c1 + 1);
  second = second.substr(0, c1 + 1) + id + second.substr(c2);
  std::ofstream(layout.FingertipMarkers()) << header << "\n"
                                           << first << "\n"
                                           << second << "\n"
                                           << rest.substr(rest.find('\n') + 1);
  try {
    Track();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    const std::string message = FormatError(e);
    EXPECT_NE(message.find("fingertips.csv"), std::string::npos) << message;
    EXPECT_NE(message.find(id), std::string::npos) << message;
  }
}

// True when one of `warnings` contains every one of `parts`.
bool Warned(const std::vector<std::string>& warnings,
            std::initializer_list<std::string> parts) {
  for (const std::string& w : warnings) {
    bool all = true;
    for (const std::string& part : parts) all &= w.find(part) != std::string::npos;
    if (all) return true;
  }
  return false;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

TEST_F(TrackStageTest, AnEmptyImageIsSkippedWithAWarningNamingIt) {
  const SessionLayout layout(dir_);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  const fs::path empty = layout.CaptureImage(1, spec.cameras[1]);
  std::ofstream(empty, std::ios::trunc).close();
  const TrackStageSummary summary = Track();
  ASSERT_EQ(summary.missing_images.size(), 1u);
  EXPECT_EQ(summary.missing_images[0], empty.string());
  EXPECT_TRUE(Warned(summary.warnings, {empty.string(), "empty file (0 bytes)"}))
      << Joined(summary.warnings);
}

// An image of another size than its camera's calibration would be measured with the
// wrong rays: skipped, with both sizes in the warning.
TEST_F(TrackStageTest, AnImageOfAnotherSizeIsSkippedWithAWarning) {
  const SessionLayout layout(dir_);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  const fs::path small = layout.CaptureImage(2, spec.cameras[0]);
  cv::imwrite(small.string(), cv::Mat(270, 480, CV_8UC1, cv::Scalar(128)));
  const TrackStageSummary summary = Track();
  ASSERT_EQ(summary.missing_images.size(), 1u);
  EXPECT_EQ(summary.missing_images[0], small.string());
  EXPECT_TRUE(Warned(summary.warnings,
                     {small.string(), "480x270 pixels", spec.cameras[0], "960x540"}))
      << Joined(summary.warnings);
  EXPECT_TRUE(summary.result.steps[2].object.ok);
}

TEST_F(TrackStageTest, SessionYamlSizesThatDifferFromTheImagesAreReported) {
  const SessionLayout layout(dir_);
  SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  spec.image_width = 1920;
  spec.image_height = 1080;
  WriteSessionSpec(layout.SessionYaml(), spec);
  const TrackStageSummary summary = Track();
  EXPECT_TRUE(summary.missing_images.empty());  // the rig's size is the one that counts
  EXPECT_TRUE(Warned(summary.warnings, {"session.yaml", "1920x1080", "960x540"}))
      << Joined(summary.warnings);
  EXPECT_EQ(summary.result.ObjectStepsTracked(), 3);
}

TEST_F(TrackStageTest, ASessionWithoutCaptureImagesIsBadInput) {
  fs::remove_all(SessionLayout(dir_).CaptureDir());
  try {
    Track();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("no capture images"), std::string::npos)
        << e.what();
  }
}

TEST_F(TrackStageTest, NoUsableCaptureImageIsBadInput) {
  const SessionLayout layout(dir_);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  for (int step = 0; step < spec.num_steps; ++step) {
    for (const std::string& camera : spec.cameras) {
      std::ofstream(layout.CaptureImage(step, camera), std::ios::trunc).close();
    }
  }
  try {
    Track();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("could be used"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hoikit
