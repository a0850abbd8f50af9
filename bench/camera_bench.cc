// Camera model cost per point: projection (ImgFromCam) and unprojection (CamFromImg,
// an iterative solve) for the wide-angle OpenCV lens of the synthetic box, and the
// renderer's per-camera ray precomputation that avoids unprojecting per image.
#include <benchmark/benchmark.h>

#include <vector>

#include "hoikit/sim/camera_rays.h"
#include "hoikit/core/random.h"
#include "hoikit/sim/wide_camera.h"

namespace {

hoikit::Camera BenchCamera() { return hoikit::MakeWideCamera({}, 1, 0); }

// Random pixels over the whole 1920x1080 image, corners included.
std::vector<Eigen::Vector2d> RandomPixels(int n) {
  hoikit::Rng rng(7);
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < n; ++i) {
    pixels.emplace_back(rng.Uniform(-0.5, 1919.5), rng.Uniform(-0.5, 1079.5));
  }
  return pixels;
}

void BM_ImgFromCam(benchmark::State& state) {
  const hoikit::Camera camera = BenchCamera();
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector2d& p : RandomPixels(4096)) {
    const Eigen::Vector2d x = *camera.CamFromImg(p);
    points.emplace_back(x.x(), x.y(), 1.0);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.ImgFromCam(points[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ImgFromCam);

void BM_CamFromImg(benchmark::State& state) {
  const hoikit::Camera camera = BenchCamera();
  const std::vector<Eigen::Vector2d> pixels = RandomPixels(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.CamFromImg(pixels[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CamFromImg);

// Every pixel of a 1920x1080 camera (warm-started Newton per row, all threads).
void BM_PrecomputeCameraRays(benchmark::State& state) {
  const hoikit::Camera camera = BenchCamera();
  for (auto _ : state) {
    benchmark::DoNotOptimize(hoikit::PrecomputeCameraRays(camera, {}, 1));
  }
  state.SetItemsProcessed(state.iterations() * camera.width * camera.height);
}
BENCHMARK(BM_PrecomputeCameraRays)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
