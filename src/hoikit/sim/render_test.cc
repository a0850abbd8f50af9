// Rendering tests: determinism, and that OpenCV's ArUco detector finds the rendered
// markers where the ground truth says they are. Small images keep them fast.
#include "hoikit/sim/render.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hoikit/sim/box_world.h"
#include "hoikit/sim/visible_corners.h"

namespace hoikit {
namespace {

BoxWorld SmallWorld(int width, int height, int steps = 4) {
  BoxWorldOptions options;
  options.lens.width = width;
  options.lens.height = height;
  options.steps = steps;
  return MakeBoxWorld(options);
}

TEST(Render, SameSeedGivesIdenticalBytes) {
  const BoxWorld world = SmallWorld(320, 180);
  const RigCamera& cam = world.rig.cameras[3];
  const CameraRays rays = PrecomputeCameraRays(cam.camera, {}, 1);
  const Scene scene = world.SceneAtStep(1);
  const cv::Mat a = RenderImage(scene, rays, cam.cam_from_rig, RenderOptions(), 42);
  const cv::Mat b = RenderImage(scene, rays, cam.cam_from_rig, RenderOptions(), 42);
  const cv::Mat c = RenderImage(scene, rays, cam.cam_from_rig, RenderOptions(), 43);
  ASSERT_EQ(a.size(), cv::Size(320, 180));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);  // the noise follows the seed
  std::vector<uchar> pa, pb;
  cv::imencode(".png", a, pa);
  cv::imencode(".png", b, pb);
  EXPECT_EQ(pa, pb);
}

struct DetectionScore {
  int expected = 0;  // fully visible markers with projected side >= 20 px
  int found = 0;     // of those, detected with the right id
  double sum_sq = 0.0;
  int corners = 0;
  int false_ids = 0;  // detected ids that are not visible at all
  double Rms() const { return corners ? std::sqrt(sum_sq / corners) : 0.0; }
};

// Runs cv::aruco on one rendered capture image and scores it against the truth.
void ScoreImage(const BoxWorld& world, int step, int camera_index,
                DetectionScore* score) {
  const RigCamera& cam = world.rig.cameras[camera_index];
  const CameraRays rays = PrecomputeCameraRays(cam.camera, {}, 1);
  const Scene scene = world.SceneAtStep(step);
  const cv::Mat image = RenderImage(scene, rays, cam.cam_from_rig, RenderOptions(),
                                    100 * step + camera_index);
  if (std::getenv("HOIKIT_SIM_DUMP") != nullptr) {
    cv::imwrite("/tmp/sim_" + cam.name + "_" + std::to_string(step) + ".png", image);
  }
  // Truth: every marker of every body, with its pose at this step.
  struct Truth {
    std::array<Eigen::Vector2d, 4> px;
    bool full = false;
  };
  std::map<int, Truth> truth;
  auto add_map = [&](const MarkerMap& map, const std::string& part, const Rigid3d& pose) {
    for (const Marker& m : map) {
      if (m.part != part) continue;
      Truth t;
      t.full = IsMarkerFullyVisible(scene, cam.cam_from_rig, cam.camera,
                                    rays.valid_radius, m, pose);
      for (int i = 0; i < 4; ++i) {
        t.px[i] = cam.camera.ImgFromCam(cam.cam_from_rig * (pose * m.corners_in_body[i]));
      }
      truth[m.id] = t;
    }
  };
  add_map(world.box_markers, "", Rigid3d());
  add_map(world.object_markers, "", world.box_from_object[step]);
  for (int f = 0; f < 4; ++f) {
    add_map(world.fingertip_markers, kFingerNames[f],
            world.box_from_object[step] * world.object_from_finger[step][f]);
  }
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners, rejected;
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_250);
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  // Half-size images: a 7x7 window (half-width 3) spans about as many marker cells as
  // the default 11x11 does at full resolution; larger windows reach the neighbouring
  // bit edges of the 11 px cells here and bias the corner.
  params->cornerRefinementWinSize = 3;
  cv::aruco::detectMarkers(image, dict, corners, ids, params, rejected);
  std::map<int, int> detected;
  for (std::size_t i = 0; i < ids.size(); ++i) detected[ids[i]] = static_cast<int>(i);
  for (const auto& [id, t] : truth) {
    double side = 0;
    for (int i = 0; i < 4; ++i) side += (t.px[i] - t.px[(i + 1) % 4]).norm() / 4;
    if (!t.full || side < 20) continue;
    ++score->expected;
    const auto it = detected.find(id);
    const bool verbose = std::getenv("HOIKIT_SIM_DUMP") != nullptr;
    if (it == detected.end()) {
      if (verbose) {
        std::printf("  missed %s id %d side %.0f at (%.0f, %.0f)\n", cam.name.c_str(), id,
                    side, t.px[0].x(), t.px[0].y());
      }
      continue;
    }
    ++score->found;
    double err = 0;
    for (int i = 0; i < 4; ++i) {
      const cv::Point2f& p = corners[it->second][i];
      err += (Eigen::Vector2d(p.x, p.y) - t.px[i]).squaredNorm();
      ++score->corners;
    }
    score->sum_sq += err;
    if (verbose) {
      std::printf("  found %s id %d side %.0f at (%.0f, %.0f) rms %.2f\n",
                  cam.name.c_str(), id, side, t.px[0].x(), t.px[0].y(),
                  std::sqrt(err / 4));
    }
  }
  for (const int id : ids) {
    if (truth.count(id) == 0) ++score->false_ids;
  }
}

// The renderer must make a detector work: >= 90 % of the markers whose projected side
// is >= 20 px are found, corners within 0.5 px RMS. At 960x540 (half the default) with two steps of every camera.
TEST(Render, ArucoDetectorFindsMarkersAtTheirTruePositions) {
  const BoxWorld world = SmallWorld(960, 540, 4);
  DetectionScore score;
  for (int step : {0, 1}) {
    for (int c = 0; c < 4; ++c) ScoreImage(world, step, c, &score);
  }
  ASSERT_GT(score.expected, 40);
  const double rate = static_cast<double>(score.found) / score.expected;
  std::printf("aruco: %d/%d found (%.1f %%), corner RMS %.3f px, %d unknown ids\n",
              score.found, score.expected, 100 * rate, score.Rms(), score.false_ids);
  EXPECT_GE(rate, 0.9);
  EXPECT_LE(score.Rms(), 0.5);
  EXPECT_EQ(score.false_ids, 0);
}

}  // namespace
}  // namespace hoikit
