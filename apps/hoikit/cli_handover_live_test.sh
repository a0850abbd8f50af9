#!/bin/sh
# CLI test of `hoikit handover --video / --images`: bad input (two inputs, a video that
# does not exist, a camera model for another image size, --out with live input) and,
# with the object and hand models (make models; exit 77 = skipped without them), a
# short video made from tests/data/objects/coffee_300x200.jpg: one well-formed JSON line
# per frame with the state, the coffee cup detected as "cup" on every frame (at
# MediaPipe's filter threshold 0.4: the moved photo scores 0.48-0.54); an image
# folder whose undecodable image is reported and skipped.
# Usage: cli_handover_live_test.sh HOIKIT TEST_VIDEO TMPDIR PHOTO
set -u
hoikit=$1
make_video=$2
tmp=$3
photo=$4
rm -rf "$tmp"
mkdir -p "$tmp/frames"
. "$(dirname "$0")/cli_test_lib.sh"

"$make_video" "$tmp/cup.avi" 6 "$photo" || fail "cannot make the test video"
camera_yaml 1280 720 >"$tmp/cam720.yaml"

expect 2 "$hoikit" handover --video "$tmp/cup.avi" --images "$tmp/frames"
err_has "exactly one of SESSION, --video F, --images DIR, --camera N"
expect 2 "$hoikit" handover --video "$tmp/cup.avi" --out "$tmp/o"
err_has "--out"
expect 3 "$hoikit" handover --video "$tmp/missing.avi"
err_has "$tmp/missing.avi"
expect 3 "$hoikit" handover --video "$tmp/cup.avi" --camera-model "$tmp/cam720.yaml"
err_has "camera model is for 1280x720 images but the frames"
err_has "are 300x200"

"$hoikit" handover --video "$tmp/cup.avi" --min-object-score 0.4 --json >"$tmp/live.jsonl" 2>"$tmp/live.err"
rc=$?
skip_without_models "model not found" "$tmp/live.err"
[ "$rc" -eq 0 ] || fail "handover --video exited $rc: $(cat "$tmp/live.err")"
/usr/bin/python3 - "$tmp/live.jsonl" "$tmp/live.err" <<'PY' || fail "handover --video output"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
summary = json.loads(open(sys.argv[2]).read().strip().splitlines()[-1])
assert [l["frame"] for l in lines] == list(range(6)), "frame numbers"
cups = [l for l in lines if any(o["class"] in ("cup", "mug") for o in l["objects"])]
assert len(cups) == 6, f"the cup found on {len(cups)} of 6 frames"
for l in lines:
    assert l["sequence"] == "live" and "state" in l and "gate" in l, l
    assert l["latency_ms"] > 0, l
    assert "hand_network" not in l and l["depth"]["status"] == "none", l  # the default path
    for o in l["objects"]:
        x0, y0, x1, y1 = o["box"]
        assert 0 < o["score"] <= 1 and x1 > x0 and y1 > y0 and "depth_m" not in o, o
assert summary["frames"] == 6 and summary["camera_guessed"], summary
assert summary["objects"].get("cup", 0) + summary["objects"].get("mug", 0) == 6, summary
PY

# An image folder with an undecodable image: reported, skipped, the rest processed.
cp "$photo" "$tmp/frames/a.jpg"
echo "not a JPEG" >"$tmp/frames/b.jpg"
expect 0 "$hoikit" handover --images "$tmp/frames"
err_has "$tmp/frames/b.jpg"
[ "$(wc -l <"$tmp/out")" -eq 1 ] || fail "expected 1 line: $(cat "$tmp/out")"
grep -q "\"image\":\"$tmp/frames/a.jpg\"" "$tmp/out" || fail "a.jpg not named"
echo "cli handover live: ok"
