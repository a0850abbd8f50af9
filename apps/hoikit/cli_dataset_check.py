#!/usr/bin/python3
"""Reads a `hoikit dataset export` back with plain Python (json, hashlib, numpy) and
checks it against the session it came from: every file's SHA-256 as the manifest says,
the expected number of samples, each sample's box_from_object and object_from_finger
equal to the session's results/ (what `hoikit track` wrote), its force readings equal
to capture/forces.csv, and its inertial labels equal to ground_truth/mass_properties.yaml
in the object frame and, through the sample's own box_from_object, in the box frame.

Usage: cli_dataset_check.py EXPORT_DIR SESSION_DIR SAMPLES
Prints "dataset check: ok" or the first difference (exit 1)."""
import csv
import hashlib
import json
import os
import re
import sys

import numpy as np


def fail(message):
    print("dataset check: " + message)
    sys.exit(1)


def opencv_matrices(path):
    """{"step_000": array} or {"step_000.thumb": array} of an OpenCV FileStorage YAML."""
    out, stack, current, data = {}, [], None, None
    with open(path) as f:
        for line in f:
            if data is not None:
                data += line
                if "]" in line:
                    values = data[data.index("[") + 1:data.index("]")]
                    flat = [float(v) for v in values.replace("\n", " ").split(",") if v.strip()]
                    out[current] = np.array(flat).reshape(rows, cols)
                    data = None
                continue
            m = re.match(r"^(\s*)([A-Za-z_][\w]*):\s*(.*)$", line)
            if not m:
                continue
            indent, key, rest = len(m.group(1)), m.group(2), m.group(3)
            while stack and stack[-1][0] >= indent:
                stack.pop()
            if key == "rows":
                rows = int(rest)
            elif key == "cols":
                cols = int(rest)
            elif key == "data":
                data = rest + "\n"
                if "]" in rest:
                    values = rest[rest.index("[") + 1:rest.index("]")]
                    out[current] = np.array([float(v) for v in values.split(",")]).reshape(rows, cols)
                    data = None
            elif rest.startswith("!!opencv-matrix"):
                current = ".".join([k for _, k in stack] + [key])
            elif rest == "":
                stack.append((indent, key))
    return out


def scalar(path, key):
    with open(path) as f:
        for line in f:
            if line.startswith(key + ":"):
                return float(line.split(":", 1)[1])
    fail("no %s in %s" % (key, path))


def main():
    export, session, expected = sys.argv[1], sys.argv[2], int(sys.argv[3])
    manifest = json.load(open(os.path.join(export, "manifest.json")))
    for name, digest in manifest["files"].items():
        with open(os.path.join(export, name), "rb") as f:
            if hashlib.sha256(f.read()).hexdigest() != digest["sha256"]:
                fail("sha256 of %s differs from the manifest's" % name)
    samples = [json.loads(line) for line in open(os.path.join(export, "index.jsonl"))]
    if len(samples) != expected or manifest["samples"] != expected:
        fail("%d samples (manifest %d), expected %d" % (len(samples), manifest["samples"], expected))

    objects = opencv_matrices(os.path.join(session, "results", "object_poses.yaml"))
    fingers = opencv_matrices(os.path.join(session, "results", "fingertip_poses.yaml"))
    truth_file = os.path.join(session, "ground_truth", "mass_properties.yaml")
    truth = opencv_matrices(truth_file)
    mass = scalar(truth_file, "mass_kg")
    com, inertia = truth["com_in_object"].reshape(3), truth["inertia_about_com"]
    with open(os.path.join(session, "capture", "forces.csv")) as f:
        rows = {int(r["step"]): r for r in csv.DictReader(l for l in f if not l.startswith("#"))}

    for s in samples:
        key = "step_%03d" % s["step"]
        pose = np.array(s["box_from_object"])
        if np.abs(pose - objects[key]).max() > 1e-12:
            fail("%s: box_from_object differs from results/object_poses.yaml" % s["id"])
        for finger, m in s["object_from_finger"].items():
            if np.abs(np.array(m) - fingers[key + "." + finger]).max() > 1e-12:
                fail("%s: object_from_finger %s differs" % (s["id"], finger))
        if len(s["object_from_finger"]) != 4 or len(s["contacts"]) != 4:
            fail("%s: not four fingertips" % s["id"])
        for finger, f in s["forces"].items():
            if f["reading_n"] != float(rows[s["step"]][finger + "_n"]):
                fail("%s: force %s differs from forces.csv" % (s["id"], finger))
        for camera, image in s["images"].items():
            if not os.path.isfile(os.path.join(export, image)):
                fail("%s: no image %s" % (s["id"], image))
        if s["rig"] != s["session"] + "/ground_truth/rig.yaml":
            fail("%s: rig %r, not the one hoikit track used" % (s["id"], s["rig"]))
        if len(s["images"]) != 4:
            fail("%s: %d images" % (s["id"], len(s["images"])))
        labels = s["labels"]
        if labels["mass_kg"] != mass:
            fail("%s: mass %r, truth %r" % (s["id"], labels["mass_kg"], mass))
        if labels["com_in_object"] != list(com) or \
                np.any(np.array(labels["inertia_about_com_in_object"]) != inertia):
            fail("%s: labels in the object frame differ from the truth" % s["id"])
        r, t = pose[:3, :3], pose[:3, 3]
        com_box, inertia_box = r @ com + t, r @ inertia @ r.T
        if np.abs(np.array(labels["com_in_box"]) - com_box).max() > 1e-12:
            fail("%s: com_in_box differs from box_from_object * com" % s["id"])
        scale = np.abs(inertia).max()
        if np.abs(np.array(labels["inertia_about_com_in_box"]) - inertia_box).max() > 1e-12 * scale:
            fail("%s: inertia_about_com_in_box differs from R I R^T" % s["id"])
    print("dataset check: ok (%d samples)" % len(samples))


main()
