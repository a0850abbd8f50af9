"""The Python module's overhead, like for like: each Python call against a C++ program
(bench/python_parity_bench.cc) doing the same work on the same data, which this script
writes as raw float64 files. The two sides alternate in blocks, on the same number of
threads, each block starting with an untimed run; the medians of the runs' wall and
process CPU times are reported.

- triangulate: hoikit.triangulate_robust on P points x 12 views (testing::RingRig's
  ring, 2 px noise, 20 % gross errors of 12-150 px, scores 0.5-1) against the C++ work
  of that call: the undistortion of every detection (MakeObservation) and
  TriangulateBatch. The C++ benchmark's own timer (TriangulateBatch alone) is printed
  too.
- hands: hoikit.evaluate_hands on F frames of 21 keypoints and 778 vertices, arrays
  converted inside the call, against EvaluateHands on frames built before the timer.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/parity_bench.py \\
        build/bench/hoikit_python_parity_bench [--points 21000] [--frames 20137] \\
        [--blocks 2] [--reps 3] [--threads 1] [--only triangulate|hands]
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import hoikit


class Times:
    """Wall-clock and process CPU seconds of each run."""

    def __init__(self):
        self.wall, self.cpu = [], []

    def add(self, wall, cpu):
        self.wall += wall
        self.cpu += cpu


def run_cpp(program, threads, *args):
    out = subprocess.run([program, str(threads), *map(str, args)], check=True,
                         capture_output=True, text=True).stdout
    return {line.split()[0]: [float(x) for x in line.split()[1:]] for line in out.splitlines()}


def time_python(reps, call, times):
    result = call()  # untimed, as the C++ side's first run
    for _ in range(reps):
        wall, cpu = time.perf_counter(), time.process_time()
        result = call()
        times.add([time.perf_counter() - wall], [time.process_time() - cpu])
    return result


def triangulation_data(points_count):
    rig = hoikit.ring_rig(num_cameras=12, radius_m=1.2, low_height_m=0.5, high_height_m=0.9,
                          target=[0.0, 0.0, 0.0], width=1920, height=1200, focal_px=1400.0,
                          k1=-0.05, k2=0.01)
    rng = np.random.default_rng(1)
    points = rng.uniform(-0.2, 0.2, (points_count, 3))
    pixels = np.stack([c.camera.project(c.cam_from_rig.transform(points))
                       for c in rig.cameras], axis=1)
    pixels += rng.normal(0.0, 2.0, pixels.shape)
    gross = rng.random(pixels.shape[:2]) < 0.2
    angle = rng.uniform(0, 2 * np.pi, gross.sum())
    length = rng.uniform(12.0, 150.0, gross.sum())
    pixels[gross] += np.column_stack([np.cos(angle), np.sin(angle)]) * length[:, None]
    scores = rng.uniform(0.5, 1.0, pixels.shape[:2])
    return rig, pixels, scores


def hand_data(frames):
    """As bench/metrics_bench.cc: an ellipsoid hand surface under a random rotation per
    frame, the prediction with 4 mm noise under a similarity."""
    rng = np.random.default_rng(3)
    template = rng.normal(size=(778, 3))
    template = template / np.linalg.norm(template, axis=1, keepdims=True) * [0.09, 0.04, 0.025]
    q = rng.normal(size=(frames, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    r = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
                 axis=1).reshape(frames, 3, 3)
    gt_v = np.einsum("fij,vj->fvi", r, template) + [0.0, 0.0, 0.5]
    c, s = np.cos(0.1), np.sin(0.1)
    similarity = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]) * (1 + 0.05 * rng.normal(size=(frames, 1, 1)))

    def perturb(a):
        noisy = a + rng.normal(0, 0.004, a.shape)
        return np.einsum("fij,fvj->fvi", similarity, noisy) + [0.01, 0.0, 0.0]

    gt_k = np.ascontiguousarray(gt_v[:, :21])
    return gt_k, perturb(gt_k), gt_v, perturb(gt_v)


def report(name, python, cpp, extra=""):
    print(f"{name} ({len(python.wall)} runs each):{extra}")
    for kind in ("wall", "cpu"):
        p = statistics.median(getattr(python, kind))
        c = statistics.median(getattr(cpp, kind))
        print(f"  {kind:4s}: Python median {p:.3f} s, C++ median {c:.3f} s: ratio {p / c:.3f} "
              f"({100 * (p / c - 1):+.1f} %)")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("program")
    parser.add_argument("--points", type=int, default=21000)
    parser.add_argument("--frames", type=int, default=20137)
    parser.add_argument("--blocks", type=int, default=2)
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--only", choices=["triangulate", "hands"])
    a = parser.parse_args()
    hoikit.set_num_threads(a.threads)
    with tempfile.TemporaryDirectory() as tmp:
        def path(name):
            return os.path.join(tmp, name)

        if a.only in (None, "triangulate"):
            rig, pixels, scores = triangulation_data(a.points)
            hoikit.write_rig_yaml(path("rig.yaml"), rig)
            pixels.tofile(path("pixels.f64"))
            scores.tofile(path("scores.f64"))
            python, cpp, batch_only = Times(), Times(), Times()
            for _ in range(a.blocks):
                out = run_cpp(a.program, a.threads, "triangulate", path("rig.yaml"),
                              path("pixels.f64"), path("scores.f64"), a.points, 12, a.reps)
                cpp.add(out["triangulate_from_pixels_wall"], out["triangulate_from_pixels_cpu"])
                batch_only.add(out["triangulate_batch_only_wall"],
                               out["triangulate_batch_only_cpu"])
                result = time_python(
                    a.reps, lambda: hoikit.triangulate_robust(rig, pixels, scores), python)
                assert result.summary.num_ok == int(out["points_ok"][0]), "different results"
            report(f"triangulate_robust, {a.points} points x 12 views", python, cpp,
                   f" C++ TriangulateBatch alone (no undistortion) median "
                   f"{statistics.median(batch_only.wall):.3f} s wall, "
                   f"{statistics.median(batch_only.cpu):.3f} s CPU; "
                   f"{a.points / statistics.median(python.wall):.0f} keypoints/s from Python")
        if a.only in (None, "hands"):
            arrays = hand_data(a.frames)
            for name, array in zip(["gt_k", "pred_k", "gt_v", "pred_v"], arrays):
                array.tofile(path(name + ".f64"))
            python, cpp = Times(), Times()
            for _ in range(a.blocks):
                out = run_cpp(a.program, a.threads, "hands", *[path(n + ".f64") for n in
                                                               ["gt_k", "pred_k", "gt_v", "pred_v"]],
                              a.frames, 778, a.reps)
                cpp.add(out["evaluate_hands_wall"], out["evaluate_hands_cpu"])
                summary = time_python(a.reps, lambda: hoikit.evaluate_hands(*arrays), python)
                same = abs(summary.vertices_pa.mean * 1e3 - out["pa_mpvpe_mm"][0]) < 1e-6
                assert same, "different results"
            report(f"evaluate_hands, {a.frames} frames", python, cpp)


if __name__ == "__main__":
    main()
