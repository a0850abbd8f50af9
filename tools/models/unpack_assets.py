"""Splits the packed assets file of @mediapipe/hands or @mediapipe/objectron into the
files its loader lists, and checks that the expected ones are there.

  usage: unpack_assets.py LOADER.js ASSETS.data OUT_DIR

The loader script calls loadPackage({"files": [{"filename", "start", "end"}, ...],
"remote_package_size": N}); each listed file is written under OUT_DIR by its base name.
"""

import json
import os
import sys

# Per package (told apart by the assets file's name): the files it must hold.
EXPECTED = {
    "hands": {"handedness.txt", "palm_detection_full.tflite", "palm_detection_lite.tflite"},
    "objectron": {"object_detection_oidv4_labelmap.txt",
                  "object_detection_ssd_mobilenetv2_oidv4_fp16.tflite"},
}


def main(argv):
    if len(argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    text = open(argv[1], encoding="utf-8").read()
    start = text.index("loadPackage(") + len("loadPackage(")
    listing, _ = json.JSONDecoder().raw_decode(text[start:])
    data = open(argv[2], "rb").read()
    if len(data) != listing["remote_package_size"]:
        raise ValueError(f"{argv[2]}: {len(data)} bytes, loader says {listing['remote_package_size']}")
    names = set()
    for f in listing["files"]:
        name = os.path.basename(f["filename"])
        names.add(name)
        with open(os.path.join(argv[3], name), "wb") as out:
            out.write(data[f["start"]:f["end"]])
    package = os.path.basename(argv[2]).split("_")[0]
    if package not in EXPECTED:
        raise ValueError(f"{argv[2]}: not the assets file of a known package")
    if not EXPECTED[package] <= names:
        raise ValueError(f"loader lists {sorted(names)}, expected {sorted(EXPECTED[package])}")
    if package == "hands":
        labels = open(os.path.join(argv[3], "handedness.txt")).read().split()
        if labels != ["Left", "Right"]:
            raise ValueError(f"handedness.txt holds {labels}, expected ['Left', 'Right']")
    else:
        labels = open(os.path.join(argv[3], "object_detection_oidv4_labelmap.txt")).read()
        labels = labels.splitlines()
        if len(labels) != 24 or labels[0] != "???" or "Coffee cup" not in labels:
            raise ValueError(f"the label map holds {labels}, expected 24 Open Images classes")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
