// The C++ side of python/bench/parity_bench.py: the same work as two Python calls, on
// the same data (raw float64 files the Python script writes), so that the Python
// module's overhead is measured like for like.
//
//   hoikit_python_parity_bench THREADS triangulate RIG.yaml PIXELS SCORES P V REPS
//     pixels (P, V, 2) and scores (P, V) as detected -> per repetition, the
//     observations (undistortion of every detection, MakeObservation) and
//     TriangulateBatch with the default options: what hoikit.triangulate_robust does.
//     Also times TriangulateBatch alone (bench/triangulate_bench.cc's timer).
//   hoikit_python_parity_bench THREADS hands GT_K PRED_K GT_V PRED_V F V REPS
//     keypoints (F, 21, 3) and vertices (F, V, 3), metres -> EvaluateHands with the
//     default options (frames built before the timer, as a C++ caller holds them).
//
// Two lines per timed quantity: "name_wall s..." and "name_cpu s...", each repetition's
// wall-clock and process CPU seconds (the CPU time is what a shared machine perturbs
// least). THREADS is given
// to SetNumThreads (the script calls hoikit.set_num_threads with the same number).
#include <Eigen/Core>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "hoikit/core/parallel.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/metrics/hand_eval.h"
#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/multiview/observation.h"

namespace {

std::vector<double> ReadDoubles(const std::string& path, std::size_t count) {
  std::vector<double> values(count);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(values.data()),
          static_cast<std::streamsize>(count * sizeof(double)));
  if (!in) {
    std::fprintf(stderr, "%s: fewer than %zu float64 values\n", path.c_str(), count);
    std::exit(3);
  }
  return values;
}

// One untimed run first: each block is a new process, whose first run would also pay
// for first-touch page faults and TBB's start (the Python side's process is warm).
template <class F>
void Time(const char* name, int repetitions, F&& f) {
  f();
  std::vector<double> wall, cpu;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("%s_wall", name);
  for (const double w : wall) std::printf(" %.6f", w);
  std::printf("\n%s_cpu", name);
  for (const double c : cpu) std::printf(" %.6f", c);
  std::printf("\n");
}

// As python/robust_triangulation.cc's BuildPointBatch: a score <= 0 is not seen.
hoikit::PointBatch Observations(const hoikit::ViewSet& views, const std::vector<double>& px,
                                const std::vector<double>& scores, int num_points) {
  const int num_views = views.size();
  hoikit::PointBatch batch;
  for (int p = 0; p < num_points; ++p) {
    for (int v = 0; v < num_views; ++v) {
      const double score = scores[p * num_views + v];
      if (score <= 0.0) continue;
      const double* u = px.data() + (p * num_views + v) * 2;
      hoikit::ViewObservation o;
      if (hoikit::MakeObservation(views, v, Eigen::Vector2d(u[0], u[1]), score, &o)) {
        batch.observations.push_back(o);
      }
    }
    batch.EndPoint();
  }
  return batch;
}

int Triangulate(char** argv) {
  const hoikit::ViewSet views = hoikit::ViewSet::FromRig(hoikit::ReadRigYaml(argv[2]).rig);
  const int p = std::atoi(argv[5]), v = std::atoi(argv[6]), reps = std::atoi(argv[7]);
  if (v != views.size()) return std::fprintf(stderr, "V is not the rig's cameras\n"), 2;
  const std::vector<double> px = ReadDoubles(argv[3], std::size_t(p) * v * 2);
  const std::vector<double> scores = ReadDoubles(argv[4], std::size_t(p) * v);
  const hoikit::BatchTriangulationOptions options;
  long ok = 0;
  Time("triangulate_from_pixels", reps, [&] {
    const hoikit::BatchTriangulation r =
        hoikit::TriangulateBatch(views, Observations(views, px, scores, p), options);
    ok = r.summary.num_ok;
  });
  const hoikit::PointBatch batch = Observations(views, px, scores, p);
  Time("triangulate_batch_only", reps,
       [&] { ok = hoikit::TriangulateBatch(views, batch, options).summary.num_ok; });
  std::printf("points_ok %ld\n", ok);
  return 0;
}

int Hands(char** argv) {
  const int f = std::atoi(argv[6]), nv = std::atoi(argv[7]), reps = std::atoi(argv[8]);
  std::vector<hoikit::HandFrame> gt(f), pred(f);
  const auto gk = ReadDoubles(argv[2], std::size_t(f) * 63);
  const auto pk = ReadDoubles(argv[3], std::size_t(f) * 63);
  const auto gv = ReadDoubles(argv[4], std::size_t(f) * nv * 3);
  const auto pv = ReadDoubles(argv[5], std::size_t(f) * nv * 3);
  using Points = Eigen::Map<const Eigen::Matrix3Xd>;
  for (int i = 0; i < f; ++i) {
    gt[i].keypoints = Points(gk.data() + i * 63, 3, 21);
    pred[i].keypoints = Points(pk.data() + i * 63, 3, 21);
    gt[i].vertices = Points(gv.data() + std::size_t(i) * nv * 3, 3, nv);
    pred[i].vertices = Points(pv.data() + std::size_t(i) * nv * 3, 3, nv);
  }
  hoikit::HandEvalSummary s;
  Time("evaluate_hands", reps, [&] { s = hoikit::EvaluateHands(gt, pred); });
  std::printf("pa_mpvpe_mm %.9f\n", s.vertices_pa ? s.vertices_pa->mean * 1e3 : 0.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 2 ? argv[2] : "";
  if (argc > 2) hoikit::SetNumThreads(std::atoi(argv[1]));
  if (what == "triangulate" && argc == 9) return Triangulate(argv + 1);
  if (what == "hands" && argc == 10) return Hands(argv + 1);
  std::fprintf(stderr,
               "usage: %s THREADS triangulate RIG.yaml PIXELS SCORES P V REPS\n"
               "       %s THREADS hands GT_K PRED_K GT_V PRED_V F V REPS\n",
               argv[0], argv[0]);
  return 2;
}
