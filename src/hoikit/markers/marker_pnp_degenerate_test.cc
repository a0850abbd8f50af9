// Marker PnP on degenerate input: markers whose four corners lie on one line (a
// corrupt map: the rotation about the line is free), a marker collapsed to one pixel,
// corners at non-finite pixels, and a marker whose corners are one world point. None
// fixes a pose: each must be not ok, and never hold a NaN.
#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/geometry/look_at.h"
#include "hoikit/markers/marker_pnp.h"

namespace hoikit {
namespace {

const Camera kCamera =
    Camera::Pinhole(CameraModel::kOpenCV, 1280, 960, 800, 800, 639.5, 479.5);

void ExpectFiniteOrFailed(const MarkerPnpResult& r,
                          const std::vector<MarkerCorrespondence>& markers) {
  if (!r.ok) {
    EXPECT_EQ(r.num_inliers, 0);
    return;
  }
  EXPECT_TRUE(r.cam_from_world.ToMatrix4().allFinite());
  EXPECT_TRUE(std::isfinite(r.rms_px));
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (r.inlier[i]) {
      EXPECT_LT(MarkerRmsPx(kCamera, r.cam_from_world, markers[i]), 3.0);
    }
  }
}

std::vector<MarkerCorrespondence> Observe(
    const Rigid3d& cam_from_world,
    const std::vector<std::array<Eigen::Vector3d, 4>>& corners_in_world) {
  std::vector<MarkerCorrespondence> out;
  for (std::size_t m = 0; m < corners_in_world.size(); ++m) {
    MarkerCorrespondence c;
    c.id = static_cast<int>(m);
    c.corners_in_world = corners_in_world[m];
    for (int k = 0; k < 4; ++k) {
      c.corners_px[k] = kCamera.ImgFromCam(cam_from_world * c.corners_in_world[k]);
    }
    out.push_back(c);
  }
  return out;
}

TEST(MarkerPnpDegenerate, AllCornersOnOneLine) {
  const Rigid3d cam_from_world =
      CamFromWorldLookingAt({0.1, -0.4, 0.3}, Eigen::Vector3d::Zero(), {0, 0, 1});
  std::vector<std::array<Eigen::Vector3d, 4>> corners;
  for (int m = 0; m < 3; ++m) {
    std::array<Eigen::Vector3d, 4> c;
    for (int k = 0; k < 4; ++k) c[k] = Eigen::Vector3d(0.01 * (4 * m + k) - 0.06, 0, 0);
    corners.push_back(c);
  }
  const auto markers = Observe(cam_from_world, corners);
  const MarkerPnpResult r = EstimatePoseFromMarkers(kCamera, markers, {});
  EXPECT_FALSE(r.ok);  // the rotation about the line is free
  ExpectFiniteOrFailed(r, markers);
}

TEST(MarkerPnpDegenerate, AMarkerCollapsedToOnePixelOrNotFinite) {
  const Rigid3d cam_from_world =
      CamFromWorldLookingAt({0.0, -0.4, 0.0}, Eigen::Vector3d::Zero(), {0, 0, 1});
  std::array<Eigen::Vector3d, 4> square = {Eigen::Vector3d(-0.02, 0, 0.02),
                                           Eigen::Vector3d(0.02, 0, 0.02),
                                           Eigen::Vector3d(0.02, 0, -0.02),
                                           Eigen::Vector3d(-0.02, 0, -0.02)};
  auto markers = Observe(cam_from_world, {square});
  for (auto& px : markers[0].corners_px) px = {640.0, 480.0};
  MarkerPnpResult r = EstimatePoseFromMarkers(kCamera, markers, {});
  EXPECT_FALSE(r.ok);
  ExpectFiniteOrFailed(r, markers);
  markers = Observe(cam_from_world, {square});
  markers[0].corners_px[2].x() = NAN;
  r = EstimatePoseFromMarkers(kCamera, markers, {});
  EXPECT_FALSE(r.ok);
  ExpectFiniteOrFailed(r, markers);
  // All world corners at one point.
  for (auto& c : square) c = Eigen::Vector3d(0.01, 0.0, 0.01);
  markers = Observe(cam_from_world, {square});
  r = EstimatePoseFromMarkers(kCamera, markers, {});
  EXPECT_FALSE(r.ok);
  ExpectFiniteOrFailed(r, markers);
}

}  // namespace
}  // namespace hoikit
