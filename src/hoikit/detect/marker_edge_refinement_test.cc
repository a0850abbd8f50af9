// Edge-based marker corners against exact projections: a marker rendered through a
// camera model (supersampled, blurred, noisy), with clutter next to a corner and
// with strong lens distortion.
#include "hoikit/detect/marker_edge_refinement.h"

#include <gtest/gtest.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "hoikit/core/error.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/detect/aruco_detection.h"

namespace hoikit {
namespace {

constexpr double kSide = 0.03;  // marker side, metres

struct EdgeScene {
  Camera camera;
  Rigid3d cam_from_marker;  // marker frame: x right, y down, z into the marker
  // A dark square occluder in the marker plane (marker frame, metres), or none.
  bool clutter = false;
  Eigen::Vector2d clutter_min, clutter_max;
};

// ArUco order: top-left, top-right, bottom-right, bottom-left, seen from the front.
std::array<Eigen::Vector3d, 4> Corners() {
  const double h = kSide / 2;
  return {Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(h, h, 0),
          Eigen::Vector3d(-h, h, 0)};
}

// Grey level of the plane point (x, y) of the marker frame: id 7's bits in a 6x6
// cell grid, a white surround, the optional dark clutter.
double Texture(const cv::Mat& bits, const EdgeScene& scene, double x, double y) {
  if (scene.clutter && x >= scene.clutter_min.x() && x <= scene.clutter_max.x() &&
      y >= scene.clutter_min.y() && y <= scene.clutter_max.y()) {
    return 30.0;
  }
  const double u = (x / kSide + 0.5) * bits.cols, v = (y / kSide + 0.5) * bits.rows;
  if (u < 0 || v < 0 || u >= bits.cols || v >= bits.rows) return 200.0;
  return bits.at<uchar>(static_cast<int>(v), static_cast<int>(u)) > 127 ? 200.0 : 20.0;
}

// Render through the camera: 8x8 jittered samples per pixel (the ray map linearised
// within the pixel), Gaussian blur (0.7 px), noise. Regular supersampling would
// quantise an axis-aligned edge to the sample grid.
cv::Mat Render(const EdgeScene& scene, double noise_grey, unsigned seed) {
  cv::Mat bits;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_250), 7, 6,
                        bits, 1);
  const Rigid3d marker_from_cam = scene.cam_from_marker.Inverse();
  const Eigen::Vector3d origin = marker_from_cam.translation;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, noise_grey);
  cv::Mat image(scene.camera.height, scene.camera.width, CV_64F);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const Eigen::Vector2d px(c, r);
      const Eigen::Vector2d n = *scene.camera.CamFromImg(px);
      const Eigen::Vector2d dx = *scene.camera.CamFromImg(px + Eigen::Vector2d(1, 0)) - n;
      const Eigen::Vector2d dy = *scene.camera.CamFromImg(px + Eigen::Vector2d(0, 1)) - n;
      double sum = 0.0;
      for (int i = 0; i < 64; ++i) {
        const double u = ((i % 8) + jitter(rng)) / 8 - 0.5,
                     v = ((i / 8) + jitter(rng)) / 8 - 0.5;
        const Eigen::Vector2d m = n + u * dx + v * dy;
        const Eigen::Vector3d ray =
            marker_from_cam.rotation * Eigen::Vector3d(m.x(), m.y(), 1);
        const Eigen::Vector3d x = origin + (-origin.z() / ray.z()) * ray;
        sum += Texture(bits, scene, x.x(), x.y());
      }
      image.at<double>(r, c) = sum / 64;
    }
  }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.7);
  cv::Mat gray(image.size(), CV_8U);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      gray.at<uchar>(r, c) =
          cv::saturate_cast<uchar>(image.at<double>(r, c) + noise(rng));
    }
  }
  return gray;
}

std::array<Eigen::Vector2d, 4> TrueCorners(const EdgeScene& scene) {
  std::array<Eigen::Vector2d, 4> px;
  const auto corners = Corners();
  for (int k = 0; k < 4; ++k)
    px[k] = scene.camera.ImgFromCam(scene.cam_from_marker * corners[k]);
  return px;
}

double MaxError(const std::array<Eigen::Vector2d, 4>& a,
                const std::array<Eigen::Vector2d, 4>& b) {
  double e = 0.0;
  for (int k = 0; k < 4; ++k) e = std::max(e, (a[k] - b[k]).norm());
  return e;
}

EdgeScene TiltedMarker(const Camera& camera, const Eigen::Vector3d& at) {
  EdgeScene s;
  s.camera = camera;
  s.cam_from_marker = Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(
                                  0.5, Eigen::Vector3d(0.3, 1.0, 0.1).normalized())),
                              at);
  return s;
}

TEST(MarkerEdgeRefinement, CornersOfACleanMarkerAreExact) {
  const Camera camera =
      Camera::Pinhole(CameraModel::kOpenCV, 320, 240, 600, 600, 159.5, 119.5);
  const EdgeScene scene = TiltedMarker(camera, Eigen::Vector3d(0.004, -0.003, 0.22));
  const cv::Mat gray = Render(scene, 1.0, 1);
  const auto truth = TrueCorners(scene);
  std::array<Eigen::Vector2d, 4> start = truth;
  for (int k = 0; k < 4; ++k)
    start[k] += Eigen::Vector2d(0.8 * (k % 2) - 0.4, 0.6 - 0.4 * k);
  const MarkerEdgeRefinement r =
      RefineMarkerCornersFromEdges(gray, nullptr, start, MarkerEdgeRefinementOptions());
  ASSERT_TRUE(r.ok);
  EXPECT_LT(MaxError(r.corners_px, truth), 0.15);
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(r.corner_sigma_px[k], 0.0);
    EXPECT_LT(r.corner_sigma_px[k], 0.2);
    EXPECT_GE(r.points_per_side[k], 20);
  }
}

// A dark surface 4 px beyond a corner (the edge of the cube a marker is printed on)
// pulls cornerSubPix's corner; the sides, measured away from the corners, do not.
TEST(MarkerEdgeRefinement, ClutterNextToACornerDoesNotPullIt) {
  const Camera camera =
      Camera::Pinhole(CameraModel::kOpenCV, 320, 240, 600, 600, 159.5, 119.5);
  EdgeScene scene = TiltedMarker(camera, Eigen::Vector3d(0.0, 0.0, 0.22));
  scene.clutter = true;  // beyond the bottom-right corner, ~1.5 mm (4 px) away
  scene.clutter_min = Eigen::Vector2d(kSide / 2 + 0.0015, kSide / 2 + 0.0015);
  scene.clutter_max = Eigen::Vector2d(kSide, kSide);
  const cv::Mat gray = Render(scene, 1.0, 2);
  const auto truth = TrueCorners(scene);
  ArucoDetectionOptions options;
  const std::vector<MarkerDetection> edges = DetectArucoMarkers(gray, options);
  options.refinement = CornerRefinement::kSubpix;
  const std::vector<MarkerDetection> subpix = DetectArucoMarkers(gray, options);
  ASSERT_EQ(edges.size(), 1u);
  ASSERT_EQ(subpix.size(), 1u);
  EXPECT_EQ(edges[0].id, 7);
  EXPECT_LT(MaxError(edges[0].corners_px, truth), 0.12);
  // What kEdges fixes: cornerSubPix's bottom-right corner is pulled by the clutter.
  EXPECT_GT(MaxError(subpix[0].corners_px, truth),
            2.0 * MaxError(edges[0].corners_px, truth));
  EXPECT_GT((subpix[0].corners_px[2] - truth[2]).norm(), 0.2);
}

// A wide-angle lens bends the sides: straight lines in undistorted coordinates with
// the camera; without it, the quadratic term takes the bending.
TEST(MarkerEdgeRefinement, DistortedSidesAreFittedInUndistortedCoordinates) {
  Camera camera = Camera::Pinhole(CameraModel::kOpenCV, 400, 300, 190, 190, 199.5, 149.5);
  camera.SetDistortion({-0.25, 0.065, 0.0, 0.0, -0.005});
  // Large and far off-centre, where the bending is strongest.
  const EdgeScene scene = TiltedMarker(camera, Eigen::Vector3d(0.085, 0.05, 0.11));
  const cv::Mat gray = Render(scene, 1.0, 3);
  const auto truth = TrueCorners(scene);
  const std::vector<MarkerDetection> with_camera =
      DetectArucoMarkers(gray, ArucoDetectionOptions(), &camera);
  const std::vector<MarkerDetection> without =
      DetectArucoMarkers(gray, ArucoDetectionOptions());
  ASSERT_EQ(with_camera.size(), 1u);
  ASSERT_EQ(without.size(), 1u);
  EXPECT_LT(MaxError(with_camera[0].corners_px, truth), 0.12);
  EXPECT_LT(MaxError(without[0].corners_px, truth), 0.3);
}

// The coarse search (ArucoDetectionOptions::max_search_width): found on a half-size
// copy, refined on the full image to the same accuracy; the marker whose corner
// nearly touches a dark surface too (re-searched at full size if the half-size copy
// merges them).
TEST(MarkerEdgeRefinement, CoarseSearchKeepsFullResolutionCorners) {
  Camera camera = Camera::Pinhole(CameraModel::kOpenCV, 400, 300, 190, 190, 199.5, 149.5);
  camera.SetDistortion({-0.25, 0.065, 0.0, 0.0, -0.005});
  EdgeScene scene = TiltedMarker(camera, Eigen::Vector3d(0.085, 0.05, 0.11));
  scene.clutter = true;  // beyond the bottom-right corner, ~1 mm away
  scene.clutter_min = Eigen::Vector2d(kSide / 2 + 0.001, kSide / 2 + 0.001);
  scene.clutter_max = Eigen::Vector2d(kSide, kSide);
  const cv::Mat gray = Render(scene, 1.0, 4);
  const auto truth = TrueCorners(scene);
  ArucoDetectionOptions options;
  options.max_search_width = 200;  // searched at 200x150
  const std::vector<MarkerDetection> coarse = DetectArucoMarkers(gray, options, &camera);
  options.max_search_width = 0;
  const std::vector<MarkerDetection> full = DetectArucoMarkers(gray, options, &camera);
  ASSERT_EQ(coarse.size(), 1u);
  ASSERT_EQ(full.size(), 1u);
  EXPECT_EQ(coarse[0].id, 7);
  EXPECT_LT(MaxError(coarse[0].corners_px, truth), 0.12);
  EXPECT_LT(MaxError(full[0].corners_px, truth), 0.12);
}

TEST(MarkerEdgeRefinement, RefusesWhatItCannotMeasure) {
  const cv::Mat flat(100, 100, CV_8U, cv::Scalar(128));
  const std::array<Eigen::Vector2d, 4> square = {
      Eigen::Vector2d(30, 30), Eigen::Vector2d(70, 30), Eigen::Vector2d(70, 70),
      Eigen::Vector2d(30, 70)};
  EXPECT_FALSE(RefineMarkerCornersFromEdges(flat, nullptr, square, {}).ok);
  const cv::Mat color(100, 100, CV_8UC3);
  EXPECT_THROW(RefineMarkerCornersFromEdges(color, nullptr, square, {}), Error);
  MarkerEdgeRefinementOptions options;
  options.cells = 2;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
