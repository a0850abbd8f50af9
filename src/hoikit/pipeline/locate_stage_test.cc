#include "hoikit/pipeline/locate_stage.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/marker_residuals_csv.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/simulate_box_stage.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

// A minimal session whose box marker map has a malformed third line.
TEST(LocateSession, MalformedMarkerMapNamesFileAndLine) {
  const testing::TempDir temp;
  const fs::path root = temp.path();
  const SessionLayout layout(root);
  SessionSpec spec;
  spec.cameras = {"left"};
  spec.image_width = 640;
  spec.image_height = 480;
  spec.marker_side_m = 0.05;
  spec.num_steps = 1;
  fs::create_directories(layout.MarkersDir());
  WriteSessionSpec(layout.SessionYaml(), spec);
  std::ofstream(layout.BoxMarkers()) << "id,x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3,z3\n"
                                     << "0,0,0,0,1,0,0,1,1,0,0,1,0\n"
                                     << "1,0,0,0,1,0,zero,1,1,0,0,1,0\n";
  try {
    LocateSession(root, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("box.csv:3"), std::string::npos) << e.what();
  }
}

// A small rendered session with the true intrinsics as results/intrinsics (as if
// calibrated), copied fresh for every test.
class LocateImagesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = new testing::TempDir("locate_stage_session");
    BoxSessionOptions options;
    options.world.steps = 2;
    options.world.lens.width = 640;
    options.world.lens.height = 360;
    options.calib.views = 1;
    options.source = "locate_stage_test";
    WriteBoxSession(source_->path(), options);
    const SessionLayout layout(source_->path());
    for (const std::string& camera : ReadSessionSpec(layout.SessionYaml()).cameras) {
      fs::create_directories(layout.Results().Intrinsics(camera).parent_path());
      fs::copy_file(layout.GroundTruth().Intrinsics(camera),
                    layout.Results().Intrinsics(camera));
    }
  }
  static void TearDownTestSuite() { delete source_; }
  void SetUp() override { fs::copy(source_->path(), dir_, fs::copy_options::recursive); }

  static testing::TempDir* source_;
  const testing::TempDir temp_;
  const fs::path dir_ = temp_.path();
  const SessionLayout layout_{dir_};
};

testing::TempDir* LocateImagesTest::source_ = nullptr;

bool AnyContains(const std::vector<std::string>& lines, const std::string& a,
                 const std::string& b) {
  for (const std::string& line : lines) {
    if (line.find(a) != std::string::npos && line.find(b) != std::string::npos)
      return true;
  }
  return false;
}

// An empty image and one of another size than the intrinsics: both skipped with a
// warning naming the file and the reason; the camera, left without images, fails.
TEST_F(LocateImagesTest, SkippedImagesAreWarnedAboutAndACameraWithoutImagesFails) {
  const std::string camera = ReadSessionSpec(layout_.SessionYaml()).cameras[0];
  const fs::path empty = layout_.CaptureImage(0, camera);
  const fs::path small = layout_.CaptureImage(1, camera);
  std::ofstream(empty, std::ios::trunc).close();
  cv::imwrite(small.string(), cv::Mat(180, 320, CV_8UC1, cv::Scalar(128)));
  const LocateSummary summary = LocateSession(dir_, {});
  std::string all;
  for (const std::string& w : summary.warnings) all += w + "\n";
  EXPECT_TRUE(AnyContains(summary.warnings, empty.string(), "empty file (0 bytes)"))
      << all;
  EXPECT_TRUE(AnyContains(summary.warnings, small.string(), "320x180 pixels")) << all;
  EXPECT_TRUE(AnyContains(summary.warnings, small.string(), "calibrated for 640x360"))
      << all;
  const CameraLocateResult& result = summary.cameras[0];
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.failure.find("none of its 2 capture images"), std::string::npos)
      << result.failure;
  EXPECT_EQ(result.unreadable.size(), 2u);
  // The residuals per marker: the located cameras' only, adding up to their markers.
  ASSERT_EQ(summary.marker_residuals, layout_.Results().dir / "marker_residuals.csv");
  std::map<std::string, int> observations;
  for (const MarkerResidualsRow& row : ReadMarkerResidualsCsv(summary.marker_residuals)) {
    observations[row.camera] += row.marker.observations;
  }
  EXPECT_EQ(observations.count(camera), 0u);
  int located = 0;
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.ok) continue;
    ++located;
    EXPECT_EQ(observations[c.name], c.extrinsics.num_markers) << c.name;
  }
  EXPECT_GT(located, 0);
}

TEST_F(LocateImagesTest, ASessionWithoutCaptureImagesIsBadInput) {
  fs::remove_all(layout_.CaptureDir());
  try {
    LocateSession(dir_, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("no capture images"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hoikit
