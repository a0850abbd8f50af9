"""evaluate_hands from Python at the size of bench/metrics_bench.cc's hand case: 20,137
frames (HO-3D v3's evaluation set) of 21 keypoints and 778 vertices passed as arrays,
every hand metric including F@5 / F@15 before and after alignment. Prints the best
wall time of three runs, array conversion included, and the process CPU time.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/metrics_bench.py [frames]
"""
import sys
import time

import numpy as np

import hoikit

frames = int(sys.argv[1]) if len(sys.argv) > 1 else 20137
rng = np.random.default_rng(3)
axes = np.array([0.09, 0.04, 0.025])
surface = rng.normal(size=(778, 3))
surface = surface / np.linalg.norm(surface, axis=1, keepdims=True) * axes
gt_vertices = surface[None] + rng.normal(0, 0.002, (frames, 778, 3))
pred_vertices = gt_vertices + rng.normal(0, 0.005, (frames, 778, 3))
gt_keypoints = gt_vertices[:, :21] + 0.0
pred_keypoints = pred_vertices[:, :21] + 0.0

best_wall, best_cpu = np.inf, np.inf
for _ in range(int(sys.argv[2]) if len(sys.argv) > 2 else 3):
    wall, cpu = time.perf_counter(), time.process_time()
    summary = hoikit.evaluate_hands(gt_keypoints, pred_keypoints, gt_vertices, pred_vertices)
    best_wall = min(best_wall, time.perf_counter() - wall)
    best_cpu = min(best_cpu, time.process_time() - cpu)
print(f"{frames} frames: {best_wall:.2f} s wall, {best_cpu:.2f} s CPU; "
      f"PA-MPVPE {1000 * summary.vertices_pa.mean:.3f} mm, F@5 {summary.fscore[0]:.4f}")
