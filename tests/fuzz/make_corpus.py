#!/usr/bin/python3
"""Writes the fuzz seed corpora (tests/data/fuzz/corpus/<target>/) from the simulators'
outputs and the formats' documented examples. Each input is the reader-selecting byte
(tests/fuzz/fuzz_harness.h) followed by the file's first lines, at most 3 KB, so the
corpora stay small.

Usage: make_corpus.py HOIKIT OUT_DIR SCRATCH_DIR
"""
import json
import os
import shutil
import subprocess
import sys

hoikit, out, scratch = sys.argv[1:4]
MAX_BYTES = 3000


def run(command, *args):
    subprocess.run([hoikit, command, "--quiet", *args], check=True,
                   stdout=subprocess.DEVNULL)


def head(path, lines=None):
    with open(path, "rb") as f:
        data = f.read()
    if lines is not None:
        data = b"".join(data.splitlines(keepends=True)[:lines])
    return data[:MAX_BYTES]


def put(target, name, selector, data):
    os.makedirs(os.path.join(out, target), exist_ok=True)
    prefix = b"" if selector is None else bytes([selector])
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(out, target, name), "wb") as f:
        f.write(prefix + data)


def crc16(data):  # CRC-16/CCITT-FALSE (firmware/src/hoikit_fw/crc16.h)
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


shutil.rmtree(scratch, ignore_errors=True)
box, mv, mono = (os.path.join(scratch, n) for n in ("box", "mv", "mono"))
run("simulate", "--threads", "1", "box", "--out", box, "--width", "320", "--height", "240",
    "--steps", "1", "--calib-views", "1")
run("simulate", "hands-multiview", "--out", mv, "--frames", "10", "--cameras", "3")
run("sync", mv)
run("simulate", "hands-mono", "--out", mono, "--subjects", "1", "--frames-per-distance",
    "1", "--distances-cm", "30", "--fit-frames", "20", "--calibration-frames", "20")
gt = os.path.join(box, "ground_truth")

# CSV (selectors as in csv_fuzz.cc).
put("csv", "marker_map", 0, head(os.path.join(box, "markers/object.csv"), 12))
put("csv", "marker_corners", 1, head(os.path.join(gt, "capture/step_000/front.csv"), 12))
put("csv", "board_corners", 2, head(os.path.join(gt, "calib/front/000.csv"), 12))
put("csv", "timestamps", 4, head(os.path.join(mv, "timestamps/cam00.csv"), 12))
put("csv", "events", 5, head(os.path.join(mv, "sync/events.csv")))
put("csv", "matches", 6, head(os.path.join(mv, "sync/matches.csv"), 12))
put("csv", "forces", 7, head(os.path.join(box, "capture/forces.csv"), 12))
put("csv", "contact_forces", 8, head(os.path.join(gt, "contact_forces.csv"), 12))
put("csv", "bop_results", 10, "scene_id,im_id,obj_id,score,R,t,time\n"
    "1,0,1,0.9,1 0 0 0 1 0 0 0 1,0 0 500,-1\n")
put("csv", "dexycb", 11, "17," + ",".join(str(i) for i in range(63)) + "\n")

# YAML (yaml_fuzz.cc).
put("yaml", "intrinsics", 0, head(os.path.join(gt, "intrinsics/front.yaml")))
put("yaml", "rig", 1, head(os.path.join(mv, "rig.yaml")))
put("yaml", "session", 2, head(os.path.join(box, "session.yaml")))
put("yaml", "poses", 3, head(os.path.join(gt, "object_poses.yaml")))
put("yaml", "mass_properties", 4, head(os.path.join(gt, "mass_properties.yaml")))
put("yaml", "modular_truth", 5, head(os.path.join(gt, "mass_properties.yaml")))

# Keypoints (keypoints_fuzz.cc).
put("keypoints", "jsonl", 0, head(os.path.join(mv, "keypoints/cam00.jsonl"), 2))
put("keypoints", "first_hand", 1, head(os.path.join(mono, "keypoints/fit.jsonl"), 2))
put("keypoints", "fit_truth", 2, '{"distance_m": 0.4, "subject": 0}\n{"distance_m": 0.5}\n')
lm = [{"x": 0.5 + 0.01 * i, "y": 0.5, "z": 0.0} for i in range(21)]
put("keypoints", "mediapipe", 3, json.dumps(
    {"frame": 3, "timestamp_ms": 100, "hand_landmarks": [lm], "hand_world_landmarks": [lm],
     "handedness": [[{"category_name": "Left", "score": 0.9}]]}))
flat = [v for i in range(21) for v in (100.0 + i, 200.0, 0.8)]
put("keypoints", "openpose", 4, json.dumps(
    {"people": [{"hand_left_keypoints_2d": flat, "hand_right_keypoints_2d": []}]}))
put("keypoints", "coco", 5, json.dumps(
    {"annotations": [{"image_id": 7, "lefthand_kpts": flat, "righthand_kpts": flat}]}))

# Evaluation files (eval_fuzz.cc).
kp = [[0.01 * i, 0.0, 0.5] for i in range(21)]
put("eval", "pred", 0, json.dumps([[kp], [[[1, 2, 3]]]]).replace("3]]]]", "NaN]]]]"))
put("eval", "point_lists", 1, json.dumps([kp, kp]))
put("eval", "hoikit_hand", 2, json.dumps({"frames": [{"keypoints": kp, "vertices": kp[:2]}]}))
put("eval", "fields", 3, json.dumps(
    {"frames": [{"frame": 0, "fields": {"rt": [0.1, None], "tr": [0.2]}}]}))
put("eval", "scene_gt", 4, json.dumps(
    {"0": [{"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_m2c": [0, 0, 500],
            "obj_id": 1}]}))
put("eval", "models_info", 5, json.dumps(
    {"1": {"diameter": 14.1, "symmetries_discrete": [[1, 0, 0, 0]]}}))
put("eval", "track_summary", 6, json.dumps(
    {"object": {"reproj_mean_px": 0.1}, "fingertips": {"thumb": {"reproj_mean_px": 0.3}}}))

# PLY (ply_fuzz.cc: the whole input is the file).
put("ply", "ascii", None, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
import struct
binary = (b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\n"
          b"property double y\nproperty double z\nproperty uchar red\nelement face 1\n"
          b"property list uchar uint vertex_indices\nend_header\n")
for v in ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)):
    binary += struct.pack("<dddB", *v, 255)
binary += struct.pack("<BIIII", 4, 0, 1, 2, 3)
put("ply", "binary", None, binary)

# Ranging calibration (ranging_fuzz.cc: the whole input is the file).
put("ranging", "calibration", None, json.dumps({
    "format": "hoikit-ranging-calibration", "version": 1,
    "subject": {"side": "left", "distance_m": 0.4, "frames": 10, "sigma_m": 0.05,
                "mu_m": 0.07, "eta_m": 0.08, "detector_contraction_px": 3.25,
                "palm_layout_m": [[0.01 * k, -0.02 * k, 0.001] for k in range(5)]},
    "paper": {"population_m": [0.06, 0.08, 0.09], "alpha_rad": 0.1, "beta_rad": 0.2,
              "snn": {"degree": 1, "coefficients": [0.5, -0.25], "centre": 50,
                      "half_range": 20, "x_min": 30, "x_max": 70, "domain_margin": 0.1,
                      "rmse": 0.01, "cv_rmse": 0.02, "cv_rmse_by_degree": [None, 0.02]},
              "snn_rel_sigma": 0.05, "triangle_rel_sigma": 0.05,
              "camera_pose_rel_sigma": 0.05, "confidence_exponent": 2}}, indent=1))

# Device protocol lines (device_line_fuzz.cc): framed requests of docs/protocol.md.
for i, body in enumerate(["1 HELLO", "2 STATUS", "3 ROT 160 300 1500", "4 HOME",
                          "5 TRIG", "6 FSR", "7 SET speed -12.5"]):
    put("device_line", "request_%d" % i, None, "%s*%04X\r" % (body, crc16(body.encode())))
