// Benchmark of the metrics at the size of the benchmarks' evaluation sets:
// - hands: 20,137 frames (HO-3D v3's evaluation set) of 21 keypoints and 778 MANO
//   vertices, every hand metric including F@5 / F@15 before and after alignment
//   (target: <= 10 s on 2 cores);
// - objects: 10,000 poses with ADD-S on 2,000-point models (target: <= 5 s).
// Synthetic data with a fixed seed; prints the median wall time of the repetitions.
//
//   hoikit_metrics_bench [--threads N] [--repetitions R] [--frames F] [--poses P]
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "hoikit/core/median.h"
#include "hoikit/core/parallel.h"
#include "hoikit/metrics/hand_eval.h"
#include "hoikit/metrics/object_eval.h"
#include "hoikit/metrics/pose_error.h"

namespace {

using hoikit::HandFrame;


// Points on an ellipsoid of hand-like size (semi-axes 9, 4, 2.5 cm): a surface, so
// the nearest-neighbour spacing is like a MANO mesh's.
Eigen::Matrix3Xd SurfacePoints(std::mt19937& rng, int n, const Eigen::Vector3d& axes) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) {
    p.col(i) = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized().cwiseProduct(axes);
  }
  return p;
}

Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng))
      .normalized()
      .toRotationMatrix();
}

// Wall seconds of each repetition; `cpu` gets the process CPU seconds (all threads) of
// each, which tells what the wall time is on idle cores when the machine is shared.
template <class F>
std::vector<double> Time(int repetitions, std::vector<double>* cpu, F&& f) {
  std::vector<double> seconds;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    cpu->push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, repetitions = 5, frames = 20137, poses = 10000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int value = std::atoi(argv[i + 1]);
    if (flag == "--threads")
      threads = value;
    else if (flag == "--repetitions")
      repetitions = std::max(1, value);
    else if (flag == "--frames")
      frames = std::max(1, value);
    else if (flag == "--poses")
      poses = std::max(1, value);
  }
  hoikit::SetNumThreads(threads);
  std::mt19937 rng(2026);
  std::normal_distribution<double> noise(0.0, 0.004);

  // Hands: ground truth, and a prediction with 4 mm noise under a similarity.
  std::vector<HandFrame> gt(frames), pred(frames);
  const Eigen::Matrix3Xd template_verts =
      SurfacePoints(rng, 778, Eigen::Vector3d(0.09, 0.04, 0.025));
  for (int f = 0; f < frames; ++f) {
    const Eigen::Matrix3d r = RandomRotation(rng);
    const Eigen::Vector3d t(0.0, 0.0, 0.5);
    gt[f].vertices = (r * template_verts).colwise() + t;
    gt[f].keypoints = gt[f].vertices.leftCols(21);
    const double s = 1.0 + 0.05 * noise(rng) / 0.004;
    const Eigen::Matrix3d dr =
        Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
    auto perturb = [&](const Eigen::Matrix3Xd& x) {
      Eigen::Matrix3Xd y = x;
      for (Eigen::Index i = 0; i < y.cols(); ++i) {
        y.col(i) += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      }
      return Eigen::Matrix3Xd(((s * dr) * y).colwise() + Eigen::Vector3d(0.01, 0, 0));
    };
    pred[f].vertices = perturb(gt[f].vertices);
    pred[f].keypoints = perturb(gt[f].keypoints);
  }
  hoikit::HandEvalSummary hand_summary;
  std::vector<double> hand_cpu, object_cpu;
  const std::vector<double> hand_times = Time(repetitions, &hand_cpu, [&] {
    hand_summary = hoikit::EvaluateHands(gt, pred);
  });
  std::printf(
      "hands: %d frames x (21 keypoints + 778 vertices), all metrics, F@5/F@15 "
      "before and after alignment, %d threads: median %.3f s (min %.3f, max %.3f, "
      "%d repetitions)\n",
      frames, threads, hoikit::UpperMedian(hand_times),
      *std::min_element(hand_times.begin(), hand_times.end()),
      *std::max_element(hand_times.begin(), hand_times.end()), repetitions);
  std::printf("  CPU time: median %.3f s (all threads)\n", hoikit::UpperMedian(hand_cpu));
  std::printf("  pa_mpjpe %.2f mm, pa_mpvpe %.2f mm, f@5 %.3f, f@15 %.3f\n",
              hand_summary.keypoints_pa.mean * 1e3, hand_summary.vertices_pa->mean * 1e3,
              hand_summary.fscore[0], hand_summary.fscore[1]);

  // Objects: 10,000 poses of 5 models with 2,000 points, errors of ~1 cm / ~5 deg.
  std::map<int, hoikit::ObjectModel> models;
  for (int id = 1; id <= 5; ++id) {
    models[id].points = SurfacePoints(rng, 2000, Eigen::Vector3d(0.05, 0.04, 0.03));
    models[id].diameter = 0.1;
  }
  std::vector<hoikit::PoseRecord> gt_poses(poses), est_poses(poses);
  for (int i = 0; i < poses; ++i) {
    auto& g = gt_poses[i];
    g.scene_id = 1;
    g.image_id = i;
    g.object_id = 1 + i % 5;
    g.pose.rotation = RandomRotation(rng);
    g.pose.translation = Eigen::Vector3d(noise(rng), noise(rng), 0.6);
    auto& e = est_poses[i];
    e = g;
    e.pose.rotation =
        Eigen::AngleAxisd(
            0.08, Eigen::Vector3d(noise(rng), noise(rng), noise(rng)).normalized())
            .toRotationMatrix() *
        g.pose.rotation;
    e.pose.translation += Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) * 2.0;
  }
  hoikit::ObjectEvalSummary object_summary;
  const std::vector<double> object_times = Time(repetitions, &object_cpu, [&] {
    object_summary = hoikit::EvaluateObjects(gt_poses, est_poses, models);
  });
  std::printf(
      "objects: %d poses, 2000-point models, ADD + ADD-S + RE/TE + AUC, %d "
      "threads: median %.3f s (min %.3f, max %.3f)\n",
      poses, threads, hoikit::UpperMedian(object_times),
      *std::min_element(object_times.begin(), object_times.end()),
      *std::max_element(object_times.begin(), object_times.end()));
  std::printf("  CPU time: median %.3f s (all threads)\n", hoikit::UpperMedian(object_cpu));
  std::printf("  adds_auc %.4f, add_auc %.4f\n", object_summary.all.adds_auc,
              object_summary.all.add_auc);
  return 0;
}
