#!/bin/sh
# CLI test of `hoikit handover --images DIR --depth DIR --hand-network SPEC.json`: six
# frames of a hand photo holding the cup photo (hoikit_test_handover_frames), aligned
# depth PNGs (the cup at 520 mm, the rest at 500 mm), frame 2's of the wrong type (a
# JPEG) and frame 3's missing, and
# a hand network that outputs 58 constant MANO values and a weak-perspective camera
# (Flatten + Gemm with zero weights, written with python3-onnx). Asserts that the gate
# and the objects use the depth (depth gaps and box depths on the frames with depth),
# that the bad depth file is named on stderr and the later frames still come out, the
# summary's depth counts, and the network's MANO values on every gated frame; and that a
# spec whose output size does not match the network is bad input naming the spec's key.
# Exit 77 (skipped) without the hand and object models or python3-onnx.
# Usage: cli_handover_live_depth_test.sh HOIKIT MAKE_FRAMES TMPDIR HAND_PHOTO CUP_PHOTO
set -u
hoikit=$1
make_frames=$2
tmp=$3
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

"$make_frames" "$4" "$5" 400 260 180 6 500 520 "$tmp/frames" "$tmp/depth" ||
  fail "cannot make the test frames"
cp "$4" "$tmp/depth/000002.png"  # a colour JPEG: not 16-bit single-channel
rm "$tmp/depth/000003.png"
camera_yaml 640 480 >"$tmp/cam.yaml"

# A depth folder that does not exist: bad input naming it.
expect 3 "$hoikit" handover --images "$tmp/frames" --depth "$tmp/nodepth"
err_has "$tmp/nodepth"

/usr/bin/python3 - "$tmp" <<'PY' || { echo "skipped: python3-onnx not usable"; exit 77; }
import sys
import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper
tmp = sys.argv[1]
mano = np.array([0.3 * np.sin(1.7 * i + 0.4) for i in range(48)] +
                [0.8 * np.cos(0.9 * i) for i in range(10)], np.float32)
cam = np.array([6.0, 0.02, -0.03], np.float32)
nodes = [helper.make_node("Flatten", ["input"], ["flat"], axis=1)]
inits, outs = [], []
for name, b in (("mano", mano), ("cam", cam)):
    nodes.append(helper.make_node("Gemm", ["flat", name + "_w", name + "_b"], [name], transB=1))
    inits += [numpy_helper.from_array(np.zeros((b.size, 3 * 8 * 8), np.float32), name + "_w"),
              numpy_helper.from_array(b, name + "_b")]
    outs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, [1, b.size]))
graph = helper.make_graph(nodes, "hand", [helper.make_tensor_value_info(
    "input", TensorProto.FLOAT, [1, 3, 8, 8])], outs, inits)
model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)])
model.ir_version = 7
onnx.save(model, tmp + "/hand.onnx")
np.savetxt(tmp + "/mano.txt", mano)
PY
cat >"$tmp/hand.json" <<'JSON'
{"model": "hand.onnx",
 "input": {"width": 8, "height": 8, "box_scale": 1.2},
 "output": {"names": ["mano", "cam"], "size": 61, "type": "mano", "camera_offset": 58}}
JSON
sed 's/"size": 61/"size": 62/' "$tmp/hand.json" >"$tmp/hand62.json"

"$hoikit" handover --images "$tmp/frames" --depth "$tmp/depth" --min-object-score 0.3 \
  --camera-model "$tmp/cam.yaml" --hand-network "$tmp/hand.json" --json \
  >"$tmp/live.jsonl" 2>"$tmp/live.err"
rc=$?
skip_without_models "model not found" "$tmp/live.err"
[ "$rc" -eq 0 ] || fail "handover --depth exited $rc: $(cat "$tmp/live.err")"
grep -q -F "$tmp/depth/000002.png" "$tmp/live.err" || fail "bad depth not named: $(cat "$tmp/live.err")"
/usr/bin/python3 - "$tmp" <<'PY' || fail "handover --depth --hand-network output"
import json, sys
tmp = sys.argv[1]
lines = [json.loads(l) for l in open(tmp + "/live.jsonl")]
summary = json.loads(open(tmp + "/live.err").read().strip().splitlines()[-1])
mano = [float(v) for v in open(tmp + "/mano.txt")]
assert [l["frame"] for l in lines] == list(range(6)), "frame numbers"
status = [l["depth"]["status"] for l in lines]
assert status == ["ok", "ok", "bad", "missing", "ok", "ok"], status
assert "000002.png" in lines[2]["depth"]["message"], lines[2]["depth"]
gaps = 0
for l in lines:
    with_depth = l["depth"]["status"] == "ok"
    for o in l["objects"]:
        if with_depth:
            assert abs(o["depth_m"] - 0.52) < 1e-9, o
        else:
            assert o.get("depth_m") is None, o
    for p in l["gate"]["pairs"]:
        if with_depth:  # the gate's depth cue read the depth image's 500 and 520 mm
            assert all(0.5 - 1e-9 <= z <= 0.52 + 1e-9 for z in p["hand_depth_m"]), p
            if p["object_depth_m"] is not None:
                assert abs(p["object_depth_m"][1] - 0.52) < 1e-9, p
                assert p["depth_gap_m"] is not None and p["depth_gap_m"] < 0.005, p
                gaps += 1
        else:
            assert p["hand_depth_m"] is None and p["object_depth_m"] is None, p
assert gaps >= 2, f"only {gaps} hand-object pairs measured with depth"
gated = [l for l in lines if l["gate"]["decision"] == "hand_object"]
assert gated, "no frame gated"
for l in lines:
    assert ("hand_network" in l) == (l["gate"]["decision"] == "hand_object"), l["frame"]
for l in gated:
    h = l["hand_network"]
    assert h["type"] == "mano" and h["side"] == "left" and h["frame"] == "camera", h
    pose = h["global_rotation"] + h["hand_pose"]
    # A left hand: the network's right hand mirrored, axis-angles (x, -y, -z).
    expected = [v if i % 3 == 0 else -v for i, v in enumerate(mano[:48])]
    assert max(abs(a - b) for a, b in zip(pose, expected)) < 1e-6, pose
    assert max(abs(a - b) for a, b in zip(h["shape"], mano[48:])) < 1e-6, h["shape"]
    assert len(h["keypoints_m"]) == 21 and h["translation_m"][2] > 0, h
assert summary["depth_ok"] == 4 and summary["depth_missing"] == 1, summary
assert summary["depth_bad"] == 1, summary
assert summary["hand_network_runs"] == len(gated), summary
PY

# A spec whose output size is not the network's: bad input naming the spec and the key.
expect 3 "$hoikit" handover --images "$tmp/frames" --hand-network "$tmp/hand62.json"
err_has "$tmp/hand62.json"
err_has "output.size"
err_has "gives 61 values"
echo "cli handover live depth: ok"
