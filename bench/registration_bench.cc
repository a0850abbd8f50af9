// Object registration (seed 003 C.1): time and accuracy of the Ceres and Adam solvers
// of Eq. 2, and the convergence basin. An irregular 10 x 6 x 4 cm blob (1,536 faces),
// 14 markers at random surface points with 0.5 mm Gaussian noise, a random body pose;
// the initial pose is the truth turned by the benchmark's argument (degrees) about a
// random axis and moved 5 mm. Each benchmark iteration runs 20 seeded trials; the
// counters are per trial: `rot_deg` and `pos_mm` the mean rotation and object-position
// errors, `ok` the fraction of trials within 3 degrees and 2 mm (the noise-limited
// accuracy is 1-2 degrees, the reported 1 sigma).
//
//   hoikit_registration_bench [--benchmark_filter=Ceres]
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hoikit/core/angles.h"
#include "hoikit/registration/global_registration.h"
#include "hoikit/registration/object_registration.h"
#include "hoikit/registration/registration_bound.h"
#include "hoikit/sim/surface_markers_world.h"
#include "hoikit/testing/meshes.h"
#include "hoikit/testing/surface_markers.h"

namespace {

using namespace hoikit;  // NOLINT: a benchmark program

constexpr int kTrials = 20;

template <bool kAdam>
void BM_Register(benchmark::State& state) {
  const TriangleMesh mesh = testing::Blob({0.05, 0.03, 0.02}, 24, 32, 0.3);
  const MeshSurface surface(mesh);
  const double angle = state.range(0) * kRadiansPerDegree;
  double rotation = 0.0, position = 0.0, ok = 0.0, trials = 0.0;
  for (auto _ : state) {
    std::mt19937 rng(42);
    for (int t = 0; t < kTrials; ++t) {
      const auto world = testing::MakeSurfaceMarkers(mesh, 14, 0.0005, rng);
      const Rigid3d init = testing::PerturbPose(world.object_from_body, angle, 0.005, rng);
      const ObjectRegistration fit = kAdam
                                         ? RegisterObjectAdam(surface, world.in_body, init)
                                         : RegisterObject(surface, world.in_body, init);
      const double r = RotationDistance(fit.object_from_body, world.object_from_body);
      const double p = (fit.object_from_body.Inverse().translation -
                        world.object_from_body.Inverse().translation)
                           .norm();
      rotation += r / kRadiansPerDegree;
      position += p * 1e3;
      ok += (r < 3 * kRadiansPerDegree && p < 0.002) ? 1.0 : 0.0;
      trials += 1.0;
    }
  }
  state.counters["rot_deg"] = rotation / trials;
  state.counters["pos_mm"] = position / trials;
  state.counters["ok"] = ok / trials;
  state.counters["trials"] = trials;
  state.SetItemsProcessed(static_cast<int64_t>(trials));
}

BENCHMARK_TEMPLATE(BM_Register, false)
    ->Name("Ceres")
    ->Arg(5)->Arg(10)->Arg(20)->Arg(30)->Arg(45)->Arg(60)->Arg(90)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Register, true)
    ->Name("Adam")
    ->Arg(5)->Arg(10)->Arg(20)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// Without an initial pose (RegisterObjectGlobally) on the simulated world's shapes
// (sim/surface_markers_world.h: 14 markers of 4 mm radius, 0.5 mm noise per axis), the
// error of the best pose or, for the symmetric box, of the alternative nearest the
// truth. Arguments: shape (0 blob, 1 tool, 2 box), inside_weight (1 or 2). Counters:
// mean errors, `ok03` the fraction within 0.3 deg and 0.5 mm, `sigma_deg` the mean
// reported 1 sigma, `alternatives` the mean count of alternatives reported, `wrong`
// the fraction where neither the best nor an alternative is within 10 degrees of the
// truth, `bound_deg` / `bound_mm` the RMS Cramer-Rao bound (registration_bound.h) and
// `rms_deg` / `rms_mm` the RMS errors to compare with it.
void BM_Global(benchmark::State& state) {
  const std::string shape = ObjectShapeNames()[state.range(0)];
  GlobalRegistrationOptions options;
  options.local.marker_radius = 0.004;
  options.local.inside_weight = static_cast<double>(state.range(1));
  double rotation = 0.0, position = 0.0, ok = 0.0, sigma = 0.0, alternatives = 0.0,
         trials = 0.0, wrong = 0.0, bound_rotation = 0.0, bound_position = 0.0,
         rotation2 = 0.0, position2 = 0.0;
  for (auto _ : state) {
    for (int t = 0; t < kTrials; ++t) {
      SurfaceMarkersWorldOptions world_options;
      world_options.shape = shape;
      world_options.seed = 100 + t;
      const SurfaceMarkersWorld world = MakeSurfaceMarkersWorld(world_options);
      const MeshSurface surface(world.mesh);
      const GlobalRegistration g = RegisterObjectGlobally(surface, world.in_body, options);
      const RegistrationBound bound =
          ComputeRegistrationBound(surface, world.in_object, world_options.noise);
      bound_rotation += std::pow(bound.rotation_rms / kRadiansPerDegree, 2);
      bound_position += std::pow(bound.translation_rms * 1e3, 2);
      double r = RotationDistance(g.best.object_from_body, world.object_from_body);
      Rigid3d nearest = g.best.object_from_body;
      for (const ObjectRegistration& a : g.alternatives) {
        const double ra = RotationDistance(a.object_from_body, world.object_from_body);
        if (ra < r) r = ra, nearest = a.object_from_body;
      }
      const double p =
          (nearest.Inverse().translation - world.object_from_body.Inverse().translation).norm();
      rotation += r / kRadiansPerDegree;
      position += p * 1e3;
      ok += (r < 0.3 * kRadiansPerDegree && p < 0.0005) ? 1.0 : 0.0;
      wrong += r > 10 * kRadiansPerDegree ? 1.0 : 0.0;
      rotation2 += std::pow(r / kRadiansPerDegree, 2);
      position2 += std::pow(p * 1e3, 2);
      sigma += g.best.rotation_sigma / kRadiansPerDegree;
      alternatives += static_cast<double>(g.alternatives.size());
      trials += 1.0;
    }
  }
  state.counters["rot_deg"] = rotation / trials;
  state.counters["pos_mm"] = position / trials;
  state.counters["ok03"] = ok / trials;
  state.counters["sigma_deg"] = sigma / trials;
  state.counters["alternatives"] = alternatives / trials;
  state.counters["wrong"] = wrong / trials;
  state.counters["rms_deg"] = std::sqrt(rotation2 / trials);
  state.counters["rms_mm"] = std::sqrt(position2 / trials);
  state.counters["bound_deg"] = std::sqrt(bound_rotation / trials);
  state.counters["bound_mm"] = std::sqrt(bound_position / trials);
  state.SetItemsProcessed(static_cast<int64_t>(trials));
}
BENCHMARK(BM_Global)
    ->Name("Global")
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
