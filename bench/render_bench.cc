// Rendering one 1920x1080 image of the synthetic box (capture step 1, each camera) and
// one calibration view, and encoding it as PNG as the session writer does.
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include "hoikit/sim/box_world.h"
#include "hoikit/sim/calib_views.h"
#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/render.h"

namespace {

using hoikit::BoxWorld;


const BoxWorld& World() {
  static const BoxWorld world = hoikit::MakeBoxWorld({});
  return world;
}

const hoikit::CameraRays& Rays(int camera) {
  static std::vector<hoikit::CameraRays> rays = [] {
    std::vector<hoikit::CameraRays> r;
    for (const auto& cam : World().rig.cameras) {
      r.push_back(hoikit::PrecomputeCameraRays(cam.camera, {}, 1));
    }
    return r;
  }();
  return rays[camera];
}

void BM_RenderCaptureImage(benchmark::State& state) {
  const int c = static_cast<int>(state.range(0));
  const BoxWorld& world = World();
  const hoikit::Scene scene = world.SceneAtStep(1);
  hoikit::RenderStats stats;
  for (auto _ : state) {
    benchmark::DoNotOptimize(hoikit::RenderImage(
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
  const hoikit::CalibViewsOptions options;
  const auto poses = hoikit::MakeCalibBoardPoses(
      Rays(0).camera, Rays(0).valid_radius, options, 1, 0);
  const hoikit::Scene scene = hoikit::MakeCalibScene(options, poses[1]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hoikit::RenderImage(scene, Rays(0), {}, {}, 1));
  }
}
BENCHMARK(BM_RenderCalibView)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePng(benchmark::State& state) {
  const BoxWorld& world = World();
  const cv::Mat image = hoikit::RenderImage(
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
