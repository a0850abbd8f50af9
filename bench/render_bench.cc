// Rendering one 1920x1080 image of the synthetic box (capture step 1, each camera) and
// one calibration view, and encoding it as PNG as the session writer does.
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include "hoikit/sim/box_world.h"
#include "hoikit/sim/calib_views.h"
#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/render.h"

namespace {

using hoikit::sim::BoxWorld;

const BoxWorld& World() {
  static const BoxWorld world = hoikit::sim::MakeBoxWorld({});
  return world;
}

const hoikit::sim::CameraRays& Rays(int camera) {
  static std::vector<hoikit::sim::CameraRays> rays = [] {
    std::vector<hoikit::sim::CameraRays> r;
    for (const auto& cam : World().rig.cameras) {
      r.push_back(hoikit::sim::PrecomputeCameraRays(cam.camera, {}, 1));
    }
    return r;
  }();
  return rays[camera];
}

void BM_RenderCaptureImage(benchmark::State& state) {
  const int c = static_cast<int>(state.range(0));
  const BoxWorld& world = World();
  const hoikit::sim::Scene scene = world.SceneAtStep(1);
  hoikit::sim::RenderStats stats;
  for (auto _ : state) {
    benchmark::DoNotOptimize(hoikit::sim::RenderImage(
        scene, Rays(c), world.rig.cameras[c].cam_from_rig, {}, 1, &stats));
  }
  state.SetLabel(world.rig.cameras[c].name + ", " +
                 std::to_string(stats.pixels_supersampled) + " px supersampled");
}
BENCHMARK(BM_RenderCaptureImage)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderCalibView(benchmark::State& state) {
  const hoikit::sim::CalibViewsOptions options;
  const auto poses = hoikit::sim::MakeCalibBoardPoses(
      Rays(0).camera, Rays(0).valid_radius, options, 1, 0);
  const hoikit::sim::Scene scene = hoikit::sim::MakeCalibScene(options, poses[1]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hoikit::sim::RenderImage(scene, Rays(0), {}, {}, 1));
  }
}
BENCHMARK(BM_RenderCalibView)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePng(benchmark::State& state) {
  const BoxWorld& world = World();
  const cv::Mat image = hoikit::sim::RenderImage(
      world.SceneAtStep(1), Rays(3), world.rig.cameras[3].cam_from_rig, {}, 1);
  std::vector<uchar> png;
  for (auto _ : state) {
    cv::imencode(".png", image, png,
                 {cv::IMWRITE_PNG_COMPRESSION, static_cast<int>(state.range(0))});
  }
  state.SetLabel(std::to_string(png.size() / 1000) + " kB");
}
BENCHMARK(BM_EncodePng)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
