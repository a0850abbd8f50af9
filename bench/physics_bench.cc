// `hoikit mass` and `hoikit physics` (the force-pose consistency check and the CoM from
// the forces) on a session on disk, timed by Google Benchmark: the stages read the
// session's files (object.yaml; forces.csv, poses, contacts) and compute, as the CLI
// does. Neither reads an image, so the session is the default one (seed 1, 20 steps)
// written with 160x90 images to stay quick to make; its object, poses and forces are
// the 1920x1080 session's. With HOIKIT_BENCH_SESSION=DIR, that session is used
// instead (physics with its results/ when it has them, else its ground truth).
//
//   hoikit_physics_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "hoikit/pipeline/mass_stage.h"
#include "hoikit/pipeline/physics_stage.h"
#include "hoikit/pipeline/simulate_box_stage.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

const fs::path& Session() {
  static const fs::path session = [] {
    if (const char* dir = std::getenv("HOIKIT_BENCH_SESSION")) return fs::path(dir);
    const fs::path dir = fs::temp_directory_path() / "hoikit_physics_bench_session";
    fs::remove_all(dir);
    BoxSessionOptions options;
    options.world.lens.width = 160;
    options.world.lens.height = 90;
    options.calib.views = 1;
    WriteBoxSession(dir, options);
    return dir;
  }();
  return session;
}

void BM_MassStage(benchmark::State& state) {
  const fs::path& session = Session();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeObjectMass(session));
}
BENCHMARK(BM_MassStage)->Unit(benchmark::kMillisecond);

void BM_PhysicsStage(benchmark::State& state) {
  const fs::path& session = Session();
  PhysicsStageOptions options;
  options.use_truth = !fs::exists(session / "results" / "contacts.csv");
  for (auto _ : state) benchmark::DoNotOptimize(CheckSessionPhysics(session, options));
}
BENCHMARK(BM_PhysicsStage)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
