"""The RANSAC triangulation from Python against bench/triangulate_bench.cc's
BM_TriangulateBatch/12/0: the same world (12-camera ring of testing::RingRig, points in
a 0.4 m cube, 2 px noise, 20 % gross errors of 12-150 px), one thread, but 21,000 points
given as one (P, V, 2) array. Prints keypoints per second; the conversion from arrays
is included in the time.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/triangulate_bench.py
"""
import sys
import time

import numpy as np

import hoikit

points_count = int(sys.argv[1]) if len(sys.argv) > 1 else 21000
rig = hoikit.ring_rig(num_cameras=12, radius_m=1.2, low_height_m=0.5, high_height_m=0.9,
                      target=[0.0, 0.0, 0.0], width=1920, height=1200, focal_px=1400.0,
                      k1=-0.05, k2=0.01)
rng = np.random.default_rng(1)
points = rng.uniform(-0.2, 0.2, (points_count, 3))
pixels = np.stack([c.camera.project(c.cam_from_rig.transform(points)) for c in rig.cameras],
                  axis=1)
pixels += rng.normal(0.0, 2.0, pixels.shape)
gross = rng.random(pixels.shape[:2]) < 0.2
angle = rng.uniform(0, 2 * np.pi, gross.sum())
length = rng.uniform(12.0, 150.0, gross.sum())
pixels[gross] += np.column_stack([np.cos(angle), np.sin(angle)]) * length[:, None]

hoikit.set_num_threads(1)
best = np.inf
for _ in range(3):
    start = time.perf_counter()
    result = hoikit.triangulate_robust(rig, pixels)
    best = min(best, time.perf_counter() - start)
error = np.linalg.norm(result.points_in_rig - points, axis=1)
print(f"{points_count} points: {best:.3f} s, {points_count / best:.0f} keypoints/s/core "
      f"(C++ inside: {result.summary.seconds:.3f} s); median error {1000 * np.median(error):.3f} mm")
