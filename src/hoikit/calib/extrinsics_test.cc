#include "hoikit/calib/extrinsics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hoikit/calib/camera_error.h"
#include "hoikit/geometry/look_at.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {

using testing::WideRadTan;

// cam_from_box of a camera at `position` looking at `target` (box frame), the box's
// z axis up unless the camera looks along it.
Rigid3d LookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const bool vertical = std::abs((target - position).normalized().z()) > 0.9;
  return CamFromWorldLookingAt(position, target,
                               vertical ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ());
}

// An open-topped box 0.5 m wide: floor z = 0 and four walls, each a 4x4 grid of 6 cm
// markers facing inwards, ids in blocks of 16 per panel.
MarkerMap BoxMap() {
  std::vector<Marker> markers;
  struct Panel {
    Eigen::Vector3d centre, normal, right;
  };
  const Panel panels[] = {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}},
                          {{-0.25, 0, 0.25}, {1, 0, 0}, {0, 1, 0}},
                          {{0.25, 0, 0.25}, {-1, 0, 0}, {0, -1, 0}},
                          {{0, -0.25, 0.25}, {0, 1, 0}, {-1, 0, 0}},
                          {{0, 0.25, 0.25}, {0, -1, 0}, {1, 0, 0}}};
  int id = 0;
  for (const Panel& p : panels) {
    const Eigen::Vector3d up = p.normal.cross(p.right);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        Eigen::Matrix3d rotation;
        rotation << p.right, up, p.normal;  // marker x right, y up, z out of the panel
        const Eigen::Vector3d centre =
            p.centre + (c - 1.5) * 0.11 * p.right + (r - 1.5) * 0.11 * up;
        Marker m;
        m.id = id++;
        m.corners_in_body = SquareMarkerCorners(0.06, Rigid3d(rotation, centre));
        markers.push_back(m);
      }
    }
  }
  return MarkerMap(markers);
}

// Detections of every marker facing the camera and inside the image, with noise.
std::vector<MarkerDetection> Detect(const Camera& camera, const Rigid3d& cam_from_box,
                                    const MarkerMap& map, double noise_px,
                                    std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, noise_px);
  const Eigen::Vector3d centre_of_cam = cam_from_box.Inverse().translation;
  std::vector<MarkerDetection> detections;
  for (const Marker& m : map) {
    // Out of the marker, towards a viewer facing it: (BL - TL) x (TR - TL).
    const Eigen::Vector3d normal =
        (m.corners_in_body[3] - m.corners_in_body[0])
            .cross(m.corners_in_body[1] - m.corners_in_body[0]);
    if (normal.dot(centre_of_cam - m.Center()) <= 0) continue;  // faces away
    MarkerDetection d;
    d.id = m.id;
    bool visible = true;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d x = cam_from_box * m.corners_in_body[k];
      const Eigen::Vector2d px = camera.ImgFromCam(x);
      visible = visible && x.z() > 0 && camera.IsInside(px, 2.0);
      d.corners_px[k] = px + Eigen::Vector2d(noise(rng), noise(rng));
    }
    if (visible) detections.push_back(d);
  }
  return detections;
}

struct ExtrinsicsScene {
  MarkerMap map = BoxMap();
  std::vector<Rigid3d> truth;
  std::vector<CameraMarkerViews> cameras;
};

ExtrinsicsScene MakeScene(double noise_px, int steps) {
  ExtrinsicsScene scene;
  std::mt19937 rng(5);
  const Eigen::Vector3d target(0, 0, 0.2);
  const std::pair<const char*, Eigen::Vector3d> placements[] = {
      {"left", {-0.2, 0.05, 0.75}},
      {"right", {0.22, -0.03, 0.72}},
      {"top", {0.02, 0.01, 0.85}},
      {"front", {0.0, -0.25, 0.7}}};
  for (const auto& [name, position] : placements) {
    const Rigid3d pose = LookAt(position, target);
    scene.truth.push_back(pose);
    CameraMarkerViews views{name, WideRadTan(), {}};
    for (int s = 0; s < steps; ++s) {
      views.images.push_back(Detect(views.camera, pose, scene.map, noise_px, rng));
    }
    scene.cameras.push_back(std::move(views));
  }
  return scene;
}

TEST(LocateCameras, RecoversPosesWithRealisticNoise) {
  const ExtrinsicsScene scene = MakeScene(0.3, 20);
  const ExtrinsicsSummary summary = LocateCameras(scene.cameras, scene.map, {});
  ASSERT_EQ(summary.cameras.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const CameraExtrinsics& result = summary.cameras[i];
    ASSERT_TRUE(result.ok) << result.name << ": " << result.failure;
    const PoseError error = ComparePoses(scene.truth[i], result.cam_from_box);
    EXPECT_LE(error.rot_err_deg, 0.05) << result.name;
    EXPECT_LE(error.trans_err_mm, 0.5) << result.name;
    EXPECT_GT(result.num_distinct_markers, 20) << result.name;
    EXPECT_EQ(result.outlier_detections, 0) << result.name;
    // Mean of a 2D Gaussian error's norm is sigma sqrt(pi / 2).
    EXPECT_NEAR(result.stats.mean_px, 0.3 * std::sqrt(M_PI / 2), 0.05) << result.name;
  }
}

TEST(LocateCameras, IgnoresAndCountsUnknownIdsAndOutliers) {
  ExtrinsicsScene scene = MakeScene(0.3, 5);
  // An id the map lacks, twice, and a known marker detected 25 px off in one image.
  MarkerDetection stranger = scene.cameras[0].images[0][0];
  stranger.id = 999;
  scene.cameras[0].images[0].push_back(stranger);
  scene.cameras[0].images[3].push_back(stranger);
  for (auto& corner : scene.cameras[0].images[1][2].corners_px) corner.x() += 25.0;
  const ExtrinsicsSummary summary = LocateCameras(scene.cameras, scene.map, {});
  const CameraExtrinsics& left = summary.cameras[0];
  ASSERT_TRUE(left.ok);
  EXPECT_EQ(left.unknown_id_detections, 2);
  EXPECT_EQ(left.unknown_ids, std::vector<int>{999});
  EXPECT_EQ(left.outlier_detections, 1);
  const PoseError error = ComparePoses(scene.truth[0], left.cam_from_box);
  EXPECT_LE(error.rot_err_deg, 0.05);
  EXPECT_LE(error.trans_err_mm, 0.5);
  // The outlier is counted against its marker, whose other 4 observations stay.
  const int off_id = scene.cameras[0].images[1][2].id;
  const auto off = std::find_if(left.markers.begin(), left.markers.end(),
                                [&](const MarkerResiduals& m) { return m.id == off_id; });
  ASSERT_NE(off, left.markers.end());
  EXPECT_EQ(off->rejected, 1);
  EXPECT_EQ(off->observations, 4);
}

// One marker detected 1 px to the right of where it is in every image, the others
// exactly: its residuals are the shift (less what the pose absorbs), the others' near 0,
// and the markers' figures add up to the camera's.
TEST(LocateCameras, PerMarkerResidualsShowTheShiftedMarker) {
  ExtrinsicsScene scene = MakeScene(1e-6, 5);
  const int shifted_id = scene.cameras[1].images[0][3].id;
  for (auto& image : scene.cameras[1].images) {
    for (MarkerDetection& d : image) {
      if (d.id != shifted_id) continue;
      for (auto& corner : d.corners_px) corner.x() += 1.0;
    }
  }
  const ExtrinsicsSummary summary = LocateCameras(scene.cameras, scene.map, {});
  const CameraExtrinsics& right = summary.cameras[1];
  ASSERT_TRUE(right.ok);
  ASSERT_EQ(static_cast<int>(right.markers.size()), right.num_distinct_markers);
  double sum_sq = 0.0;
  int observations = 0;
  for (std::size_t m = 0; m < right.markers.size(); ++m) {
    const MarkerResiduals& r = right.markers[m];
    if (m > 0) {
      EXPECT_LT(right.markers[m - 1].id, r.id);
    }
    EXPECT_EQ(r.observations, 5) << r.id;
    EXPECT_EQ(r.rejected, 0) << r.id;
    EXPECT_GE(r.max_px, r.rms_px) << r.id;
    if (r.id == shifted_id) {
      EXPECT_GT(r.rms_px, 0.85);
      EXPECT_LT(r.rms_px, 1.0);
    } else {
      EXPECT_LT(r.rms_px, 0.1) << r.id;
    }
    sum_sq += r.rms_px * r.rms_px * 4 * r.observations;
    observations += r.observations;
  }
  EXPECT_EQ(observations, right.num_markers);
  EXPECT_NEAR(std::sqrt(sum_sq / (4 * observations)), right.stats.rms_px, 1e-12);
}

TEST(LocateCameras, CameraWithoutMarkersFailsAlone) {
  ExtrinsicsScene scene = MakeScene(0.3, 3);
  for (auto& image : scene.cameras[2].images) image.clear();
  const ExtrinsicsSummary summary = LocateCameras(scene.cameras, scene.map, {});
  EXPECT_FALSE(summary.cameras[2].ok);
  EXPECT_NE(summary.cameras[2].failure.find("no marker"), std::string::npos);
  EXPECT_TRUE(summary.cameras[0].ok);
  EXPECT_TRUE(summary.cameras[3].ok);
}

TEST(EstimatePoseFromMarkers, SingleMarkerAmbiguityIsResolvedByTheOthers) {
  const ExtrinsicsScene scene = MakeScene(0.5, 1);
  const CameraMarkerViews& views = scene.cameras[1];
  std::vector<MarkerCorrespondence> markers;
  for (const MarkerDetection& d : views.images[0]) {
    MarkerCorrespondence c;
    c.id = d.id;
    c.corners_in_world = scene.map.Find(d.id)->corners_in_body;
    c.corners_px = d.corners_px;
    markers.push_back(c);
  }
  const MarkerPnpResult pnp = EstimatePoseFromMarkers(views.camera, markers, {});
  ASSERT_TRUE(pnp.ok);
  EXPECT_EQ(pnp.num_inliers, static_cast<int>(markers.size()));
  EXPECT_LE(ComparePoses(scene.truth[1], pnp.cam_from_world).rot_err_deg, 0.2);
}

}  // namespace
}  // namespace hoikit
