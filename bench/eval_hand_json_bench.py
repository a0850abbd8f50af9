#!/usr/bin/python3
"""hoikit eval hand on FreiHAND-sized files against Python's own json.load.

Writes, once, FreiHAND-layout files of N frames (default 20,137, FreiHAND's count):
  pred.json           [xyz_list, verts_list], per frame 21 x [x, y, z] and 778 x [x, y, z]
  training_xyz.json   the ground truth's keypoints, a list of frames of 21 x [x, y, z]
  training_verts.json the ground truth's vertices, a list of frames of 778 x [x, y, z]
(metres, written by json.dump with its default separators like FreiHAND's own scripts,
about 1.0 GB of predictions and 0.8 GB of ground truth), then in one run times
  hoikit eval hand --format freihand --pred pred.json --gt-xyz ... --gt-verts ...
and
  /usr/bin/python3 -c "import json; [json.load(open(f)) for f in FILES]"
each as a child process (wall time and peak resident memory from wait4), and prints
both, the ratio hoikit / Python and hoikit's metrics.

Measured on this 2-core machine while ~6 other builds ran (load 16-30, so wall times
are several times an idle machine's; the CPU times are steadier), 20,137 frames,
pred.json 1.05 GB, training_xyz.json 0.03 GB, training_verts.json 1.02 GB:
  nlohmann (before)   46:49 wall, 283 s user + 26 s sys, peak RSS 3.57 GB
  simdjson stream     5:34 wall, 27 s user + 2.3 s sys, peak RSS 0.85 GB
  one run of this script: hoikit 356.9 s, peak RSS 0.87 GB; json.load 1961.9 s,
  peak RSS 7.53 GB; ratio 0.182 (an earlier run, before the scanner's eight-byte
  skip and at a lower load: 94.4 s against 349.4 s, 0.270)
The metrics (nanoflann's F-score trees) are now about 2/3 of hoikit's CPU time.
The printed figures of both binaries are identical to the last digit (--json).

Usage: bench/eval_hand_json_bench.py HOIKIT [--dir DIR] [--frames N] [--repeat R]
  HOIKIT   the hoikit executable (build/apps/hoikit/hoikit)
  --dir    where the files are (written when missing; default: a temporary folder,
           removed afterwards)
  --frames frames to write (default 20137)
  --repeat runs of each command; the fastest is reported (default 1)
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

NUM_KEYPOINTS = 21
NUM_VERTICES = 778
FILES = ("pred.json", "training_xyz.json", "training_verts.json")


def write_frames(path, frames_of, n, chunk=500):
    """Writes a JSON list of n frames, frames_of(begin, end) giving (end-begin, P, 3)."""
    with open(path, "w") as out:
        out.write("[")
        for begin in range(0, n, chunk):
            end = min(n, begin + chunk)
            text = json.dumps(frames_of(begin, end).tolist())
            if begin > 0:
                out.write(", ")
            out.write(text[1:-1])
        out.write("]")


def write_files(folder, n):
    """FreiHAND-like hands: a fixed hand shape moved per frame, ~1 cm prediction noise;
    frame 7's prediction is NaN (a failed frame, as Python writes it)."""
    rng = np.random.default_rng(2026)
    hand_k = rng.uniform(-0.08, 0.08, (NUM_KEYPOINTS, 3))
    hand_v = rng.uniform(-0.08, 0.08, (NUM_VERTICES, 3))
    offsets = rng.uniform(-0.1, 0.1, (n, 3)) + np.array([0.0, 0.0, 0.6])
    noise_seed = {"gt": 1, "pred": 2}

    def frames(shape, which, begin, end):
        r = np.random.default_rng([noise_seed[which], begin])
        base = shape[None, :, :] + offsets[begin:end, None, :]
        out = base + r.normal(0.0, 0.002, base.shape)
        if which == "pred":
            out = out + r.normal(0.0, 0.01, base.shape)
            if begin <= 7 < end:
                out[7 - begin] = np.nan
        return out

    tmp = os.path.join(folder, "pred_xyz.part")
    write_frames(tmp, lambda b, e: frames(hand_k, "pred", b, e), n)
    tmp_v = os.path.join(folder, "pred_verts.part")
    write_frames(tmp_v, lambda b, e: frames(hand_v, "pred", b, e), n)
    with open(os.path.join(folder, "pred.json"), "w") as out:
        out.write("[")
        with open(tmp) as f:
            shutil.copyfileobj(f, out)
        out.write(", ")
        with open(tmp_v) as f:
            shutil.copyfileobj(f, out)
        out.write("]")
    os.remove(tmp)
    os.remove(tmp_v)
    write_frames(os.path.join(folder, "training_xyz.json"),
                 lambda b, e: frames(hand_k, "gt", b, e), n)
    write_frames(os.path.join(folder, "training_verts.json"),
                 lambda b, e: frames(hand_v, "gt", b, e), n)


def run(command):
    """Runs command; returns (wall seconds, peak RSS bytes, stdout)."""
    start = time.monotonic()
    child = subprocess.Popen(command, stdout=subprocess.PIPE)
    out = child.stdout.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.monotonic() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        sys.exit(f"{command[0]} failed with exit code {child.returncode}")
    return wall, usage.ru_maxrss * 1024, out.decode()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("hoikit")
    parser.add_argument("--dir")
    parser.add_argument("--frames", type=int, default=20137)
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args()

    folder = args.dir or tempfile.mkdtemp(prefix="hoikit_eval_hand_bench_")
    os.makedirs(folder, exist_ok=True)
    paths = [os.path.join(folder, f) for f in FILES]
    try:
        if not all(os.path.exists(p) for p in paths):
            start = time.monotonic()
            write_files(folder, args.frames)
            print(f"wrote {args.frames} frames in {time.monotonic() - start:.0f} s")
        sizes = [os.path.getsize(p) / 1e9 for p in paths]
        print("files: " + ", ".join(f"{f} {s:.2f} GB" for f, s in zip(FILES, sizes)))
        hoikit = [args.hoikit, "eval", "hand", "--format", "freihand", "--pred", paths[0],
                  "--gt-xyz", paths[1], "--gt-verts", paths[2]]
        python = ["/usr/bin/python3", "-c",
                  "import json, sys; [json.load(open(f)) for f in sys.argv[1:]]"] + paths
        h = min((run(hoikit) for _ in range(args.repeat)), key=lambda r: r[0])
        p = min((run(python) for _ in range(args.repeat)), key=lambda r: r[0])
        print(h[2].rstrip())
        print(f"hoikit eval hand: {h[0]:.2f} s wall, peak RSS {h[1] / 1e9:.2f} GB")
        print(f"python json.load: {p[0]:.2f} s wall, peak RSS {p[1] / 1e9:.2f} GB")
        print(f"ratio hoikit / json.load: {h[0] / p[0]:.3f}")
    finally:
        if not args.dir:
            shutil.rmtree(folder)


if __name__ == "__main__":
    main()
