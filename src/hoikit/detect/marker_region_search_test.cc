// The region search against the whole-image search and against the true corners on a
// synthetic sequence: fronto-parallel ArUco markers pasted at known pixel positions
// (blurred), an "object" of two markers moving a few pixels per image and a
// "fingertip" of one marker that may jump far away.
#include "hoikit/detect/marker_region_search.h"

#include <gtest/gtest.h>

#include <functional>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

constexpr int kRegionTestSidePx = 60;  // marker side, border included
constexpr int kObjectA = 100, kObjectB = 101, kFingertip = 120, kBoxMarker = 7;

struct PastedMarker {
  int id;
  cv::Point top_left;  // of the marker's first (black border) pixel
};

// A white 640x480 image with the markers pasted, blurred (0.7 px).
cv::Mat RenderPasted(const std::vector<PastedMarker>& markers) {
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(210));
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_250);
  for (const PastedMarker& m : markers) {
    cv::Mat drawn;
    cv::aruco::drawMarker(dictionary, m.id, kRegionTestSidePx, drawn, 1);
    cv::Mat dark = drawn * (170.0 / 255.0) + 25.0;  // 25 black, 195 white
    dark.copyTo(
        image(cv::Rect(m.top_left, cv::Size(kRegionTestSidePx, kRegionTestSidePx))));
  }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.7);
  return image;
}

// True corners (ArUco order) in OpenCV pixels: a pixel's centre is its integer position,
// so the marker's outer edge lies half a pixel before its first pixel.
std::array<Eigen::Vector2d, 4> PastedTrueCorners(const PastedMarker& m) {
  const double x0 = m.top_left.x - 0.5, y0 = m.top_left.y - 0.5;
  const double x1 = x0 + kRegionTestSidePx, y1 = y0 + kRegionTestSidePx;
  return {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x1, y1),
          Eigen::Vector2d(x0, y1)};
}

const MarkerDetection* FindDetected(const std::vector<MarkerDetection>& markers, int id) {
  for (const MarkerDetection& d : markers) {
    if (d.id == id) return &d;
  }
  return nullptr;
}

// The scene at image `i`: the object (two markers side by side) moving by (9, 6) px
// per image, the fingertip below it (or at `fingertip_at` when given), and a box
// marker far from both.
std::vector<PastedMarker> SceneAt(int i, std::optional<cv::Point> fingertip_at = {}) {
  const cv::Point object(120 + 9 * i, 100 + 6 * i);
  return {{kObjectA, object},
          {kObjectB, object + cv::Point(80, 0)},
          {kFingertip, fingertip_at.value_or(object + cv::Point(40, 90))},
          {kBoxMarker, cv::Point(540, 380)}};
}

class MarkerRegionSearchTest : public ::testing::Test {
 protected:
  const std::vector<std::vector<int>> bodies_ = {{kObjectA, kObjectB}, {kFingertip}};
  MarkerRegionSearchOptions region_;
  ArucoDetectionOptions aruco_;

  // Every marker of interest of `scene` found at its true corners.
  void ExpectTrue(const std::vector<MarkerDetection>& found,
                  const std::vector<PastedMarker>& scene) {
    for (const PastedMarker& m : scene) {
      if (m.id == kBoxMarker) continue;
      const MarkerDetection* d = FindDetected(found, m.id);
      ASSERT_NE(d, nullptr) << "marker " << m.id;
      for (int k = 0; k < 4; ++k) {
        EXPECT_LT((d->corners_px[k] - PastedTrueCorners(m)[k]).norm(), 0.1)
            << "marker " << m.id << " corner " << k;
      }
    }
  }
};

TEST_F(MarkerRegionSearchTest, SameCornersAsTheWholeImageSearchAlongASequence) {
  std::vector<MarkerDetection> previous;
  for (int i = 0; i < 6; ++i) {
    const std::vector<PastedMarker> scene = SceneAt(i);
    const cv::Mat gray = RenderPasted(scene);
    const MarkerRegionSearch search =
        DetectArucoMarkersNear(gray, previous, bodies_, region_, aruco_);
    EXPECT_EQ(search.whole_image, i == 0) << "image " << i << ": " << search.reason;
    ExpectTrue(search.markers, scene);
    // The box marker lies outside the region after the first image.
    EXPECT_EQ(FindDetected(search.markers, kBoxMarker) != nullptr, i == 0)
        << "image " << i;
    const std::vector<MarkerDetection> whole = DetectArucoMarkers(gray, aruco_);
    for (int id : {kObjectA, kObjectB, kFingertip}) {
      const MarkerDetection* a = FindDetected(search.markers, id);
      const MarkerDetection* b = FindDetected(whole, id);
      ASSERT_TRUE(a != nullptr && b != nullptr) << "image " << i << " marker " << id;
      for (int k = 0; k < 4; ++k) {
        EXPECT_LT((a->corners_px[k] - b->corners_px[k]).norm(), 1e-9)
            << "image " << i << " marker " << id << " corner " << k;
      }
    }
    previous = search.markers;
  }
}

TEST_F(MarkerRegionSearchTest, AFingertipThatJumpsOutOfTheRegionIsFoundByTheLookout) {
  region_.lookout_width = 320;  // the lookout on a half-size copy
  const std::vector<PastedMarker> before = SceneAt(2);
  const std::vector<MarkerDetection> previous =
      DetectArucoMarkersNear(RenderPasted(before), {}, bodies_, region_, aruco_).markers;
  const std::vector<PastedMarker> jumped = SceneAt(3, cv::Point(500, 60));
  const MarkerRegionSearch search =
      DetectArucoMarkersNear(RenderPasted(jumped), previous, bodies_, region_, aruco_);
  EXPECT_FALSE(search.whole_image) << search.reason;
  EXPECT_FALSE(search.region.contains(jumped[2].top_left));  // it did jump out
  EXPECT_TRUE(search.looked_out);
  EXPECT_EQ(search.found_outside, 1);
  ExpectTrue(search.markers, jumped);
}

TEST_F(MarkerRegionSearchTest, AnObjectThatJumpsOutOfTheRegionIsFoundByTheLookout) {
  region_.lookout_width = 320;
  const std::vector<MarkerDetection> previous =
      DetectArucoMarkersNear(RenderPasted(SceneAt(2)), {}, bodies_, region_, aruco_)
          .markers;
  std::vector<PastedMarker> jumped = SceneAt(3);
  jumped[0].top_left = cv::Point(380, 300);  // both object markers, side by side
  jumped[1].top_left = cv::Point(460, 300);
  const MarkerRegionSearch search =
      DetectArucoMarkersNear(RenderPasted(jumped), previous, bodies_, region_, aruco_);
  EXPECT_FALSE(search.whole_image) << search.reason;
  EXPECT_FALSE(search.region.contains(jumped[0].top_left));
  EXPECT_EQ(search.found_outside, 2);
  ExpectTrue(search.markers, jumped);
}

TEST_F(MarkerRegionSearchTest, WithoutTheLookoutAJumpSendsTheSearchToTheWholeImage) {
  region_.lookout_width = 0;
  const std::vector<MarkerDetection> previous =
      DetectArucoMarkersNear(RenderPasted(SceneAt(2)), {}, bodies_, region_, aruco_)
          .markers;
  const std::vector<PastedMarker> jumped = SceneAt(3, cv::Point(500, 60));
  const MarkerRegionSearch search =
      DetectArucoMarkersNear(RenderPasted(jumped), previous, bodies_, region_, aruco_);
  EXPECT_TRUE(search.whole_image);
  EXPECT_NE(search.reason.find("not in the region"), std::string::npos) << search.reason;
  ExpectTrue(search.markers, jumped);
}

TEST_F(MarkerRegionSearchTest, AnObjectLeavingTheRegionSendsTheSearchToTheWholeImage) {
  const std::vector<MarkerDetection> previous =
      DetectArucoMarkersNear(RenderPasted(SceneAt(0)), {}, bodies_, region_, aruco_)
          .markers;
  // The whole scene moved by 110 px to the right: marker 101 is cut by the region's
  // right side (64 px beyond the previous markers), 100 lies close to it.
  std::vector<PastedMarker> moved = SceneAt(0);
  for (PastedMarker& m : moved) {
    if (m.id != kBoxMarker) m.top_left.x += 110;
  }
  const MarkerRegionSearch search =
      DetectArucoMarkersNear(RenderPasted(moved), previous, bodies_, region_, aruco_);
  EXPECT_TRUE(search.whole_image);
  EXPECT_NE(search.reason.find("region's side"), std::string::npos) << search.reason;
  ExpectTrue(search.markers, moved);
}

TEST_F(MarkerRegionSearchTest, OffOrWithoutPreviousMarkersTheWholeImageIsSearched) {
  const std::vector<PastedMarker> scene = SceneAt(1);
  const cv::Mat gray = RenderPasted(scene);
  const MarkerRegionSearch first =
      DetectArucoMarkersNear(gray, {}, bodies_, region_, aruco_);
  EXPECT_TRUE(first.whole_image);
  EXPECT_TRUE(first.region.empty());
  EXPECT_NE(FindDetected(first.markers, kBoxMarker), nullptr);
  ExpectTrue(first.markers, scene);
  region_.enabled = false;
  const MarkerRegionSearch off =
      DetectArucoMarkersNear(gray, first.markers, bodies_, region_, aruco_);
  EXPECT_TRUE(off.whole_image);
  EXPECT_EQ(off.markers.size(), first.markers.size());
}

TEST_F(MarkerRegionSearchTest, OptionsAreChecked) {
  const cv::Mat gray = RenderPasted(SceneAt(0));
  for (const auto& bad : std::vector<std::function<void(MarkerRegionSearchOptions*)>>{
           [](MarkerRegionSearchOptions* o) { o->margin_fraction = -0.1; },
           [](MarkerRegionSearchOptions* o) { o->guard_px = 4; },
           [](MarkerRegionSearchOptions* o) { o->lookout_width = 100; }}) {
    MarkerRegionSearchOptions options;
    bad(&options);
    EXPECT_THROW(DetectArucoMarkersNear(gray, {}, bodies_, options, aruco_), Error);
  }
}

}  // namespace
}  // namespace hoikit
