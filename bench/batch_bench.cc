// `hoikit batch` on this machine against running the same sessions one after another
// with all threads: the batching must cost nothing (docs/batch.md "Throughput"). Four
// small box sessions (640x360, 2 steps, 6 calibration views) are written once; each
// iteration runs `hoikit run` on all of them, either as four plain runs in a row
// (`--threads 0`, every core) or as one `hoikit batch run --force --jobs J` (J sessions
// at once, cores/J threads each). Compare the medians of the rows in one run:
//
//   hoikit_batch_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/core/subprocess.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
constexpr int kSessions = 4;

void Run(const std::vector<std::string>& arguments) {
  const ProcessResult r = RunProcess(HOIKIT_EXECUTABLE, arguments, "");
  if (r.exit_code != 0) ThrowIo("hoikit failed: " + r.standard_error);
}

const std::vector<std::string>& Sessions() {
  static const std::vector<std::string> sessions = [] {
    const fs::path dir = fs::temp_directory_path() / "hoikit_batch_bench";
    fs::remove_all(dir);
    Run({"simulate", "--quiet", "box", "--out", (dir / "base").string(), "--width", "640",
         "--height", "360", "--steps", "2", "--calib-views", "6"});
    std::vector<std::string> paths;
    for (int i = 0; i < kSessions; ++i) {
      const fs::path s = dir / ("s" + std::to_string(i));
      fs::copy(dir / "base", s, fs::copy_options::recursive);
      paths.push_back(s.string());
    }
    return paths;
  }();
  return sessions;
}

void BM_OneAfterAnother(benchmark::State& state) {
  for (auto _ : state) {
    for (const std::string& s : Sessions()) Run({"run", "--quiet", "--threads", "0", s});
  }
  state.counters["sessions_per_s"] =
      benchmark::Counter(kSessions, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_OneAfterAnother)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_Batch(benchmark::State& state) {
  std::vector<std::string> arguments = {"batch", "--quiet", "run", "--force", "--jobs",
                                        std::to_string(state.range(0))};
  arguments.insert(arguments.end(), Sessions().begin(), Sessions().end());
  for (auto _ : state) Run(arguments);
  state.counters["sessions_per_s"] =
      benchmark::Counter(kSessions, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Batch)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
