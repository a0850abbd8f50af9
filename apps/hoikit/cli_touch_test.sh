#!/bin/sh
# CLI test of `hoikit touch`: bad input (no source, two sources, a video that does not
# exist or does not decode, a camera model for another image size, a folder without
# images) and, with the hand models (make models; exit 77 = skipped without them), a
# 640x480 video made from tests/data/hands/left_palm_a.jpg: one JSON line per frame
# with a distance, its 1σ and the latency, the palm detector only on the first frame,
# the summary with the latency percentiles; an image folder with an undecodable image
# (skipped, the rest ranged); and the pipe `hands detect --video | range --keypoints -`.
# Usage: cli_touch_test.sh HOIKIT TEST_VIDEO TMPDIR PHOTO
set -u
hoikit=$1
make_video=$2
tmp=$3
photo=$4
rm -rf "$tmp"
mkdir -p "$tmp/frames"
. "$(dirname "$0")/cli_test_lib.sh"

camera_yaml 640 480 >"$tmp/cam.yaml"
camera_yaml 1280 720 >"$tmp/cam720.yaml"
"$make_video" "$tmp/hand.avi" 10 "$photo" 640 480 || fail "cannot make the test video"

# Bad input: usage (2) and bad input (3), each naming what is wrong.
expect 2 "$hoikit" touch --camera-model "$tmp/cam.yaml"
err_has "exactly one of --camera N, --video F, --images DIR"
expect 2 "$hoikit" touch --video "$tmp/hand.avi" --images "$tmp/frames" --camera-model "$tmp/cam.yaml"
expect 2 "$hoikit" touch --video "$tmp/hand.avi"
expect 2 "$hoikit" touch --video "$tmp/hand.avi" --camera-model "$tmp/cam.yaml" --model huge
expect 3 "$hoikit" touch --video "$tmp/missing.avi" --camera-model "$tmp/cam.yaml"
err_has "$tmp/missing.avi"
err_has "cannot open the video"
echo "not a video" >"$tmp/garbage.avi"
expect 3 "$hoikit" touch --video "$tmp/garbage.avi" --camera-model "$tmp/cam.yaml"
err_has "$tmp/garbage.avi"
expect 3 "$hoikit" touch --video "$tmp/hand.avi" --camera-model "$tmp/missing.yaml"
err_has "$tmp/missing.yaml"
expect 3 "$hoikit" touch --video "$tmp/hand.avi" --camera-model "$tmp/cam720.yaml"
err_has "camera model is for 1280x720 images but the frames"
err_has "are 640x480"
err_has "$tmp/cam720.yaml"
expect 3 "$hoikit" touch --images "$tmp/frames" --camera-model "$tmp/cam.yaml"
err_has "no image files"

# The video, end to end (skipped without the hand models).
"$hoikit" touch --video "$tmp/hand.avi" --camera-model "$tmp/cam.yaml" --json \
  >"$tmp/touch.jsonl" 2>"$tmp/touch.err"
rc=$?
skip_without_models "hand model not found" "$tmp/touch.err"
[ "$rc" -eq 0 ] || fail "touch --video exited $rc: $(cat "$tmp/touch.err")"
[ "$(wc -l <"$tmp/touch.jsonl")" -eq 10 ] || fail "expected 10 lines: $(cat "$tmp/touch.jsonl")"
/usr/bin/python3 - "$tmp/touch.jsonl" "$tmp/touch.err" <<'PY' || fail "touch output"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
summary = json.loads(open(sys.argv[2]).read().strip().splitlines()[-1])
assert [l["frame"] for l in lines] == list(range(10)), "frame numbers"
assert abs(lines[1]["t"] - 1 / 30) < 1e-6, "container time"
ranged = [l for l in lines if l["distance"] is not None]
assert len(ranged) >= 9, f"only {len(ranged)} of 10 frames ranged"
for l in ranged:
    assert 0.05 < l["distance"] < 2.0, l
    assert 0 < l["distance_sigma"] < l["distance"], l
for l in lines:
    assert l["latency_ms"] >= l["detect_ms"] > 0, l
    assert l["state"] in ("away", "hover", "pressed"), l
assert lines[0]["palm_detector"], "the first frame runs the palm detector"
assert sum(l["palm_detector"] for l in lines) <= 2, "the hand was not tracked"
assert summary["frames"] == 10 and summary["ranged"] == len(ranged), summary
assert 0 < summary["latency_median_ms"] <= summary["latency_p95_ms"] <= summary["latency_max_ms"], summary
assert set(summary["stage_ms"]) == {"wait", "detect", "range", "output"}, summary
PY

# An image folder: an undecodable image is reported and skipped, the rest go on.
cp "$photo" "$tmp/frames/a.jpg"
echo "not a JPEG" >"$tmp/frames/b.jpg"
cp "$photo" "$tmp/frames/c.jpg"
expect 0 "$hoikit" touch --images "$tmp/frames" --camera-model "$tmp/cam.yaml" --json
err_has "$tmp/frames/b.jpg"
err_has "frame skipped"
[ "$(wc -l <"$tmp/out")" -eq 2 ] || fail "expected 2 lines: $(cat "$tmp/out")"
grep -q "\"image\":\"$tmp/frames/c.jpg\"" "$tmp/out" || fail "c.jpg not named: $(cat "$tmp/out")"
grep -q '"skipped":1' "$tmp/err" || fail "summary lacks the skipped frame: $(cat "$tmp/err")"

# The two-process pipe gives the same frames.
"$hoikit" hands detect --video "$tmp/hand.avi" --quiet |
  "$hoikit" range --camera "$tmp/cam.yaml" --keypoints - >"$tmp/pipe.jsonl" 2>"$tmp/pipe.err" ||
  fail "pipe: $(cat "$tmp/pipe.err")"
[ "$(wc -l <"$tmp/pipe.jsonl")" -eq 10 ] || fail "pipe: expected 10 lines: $(cat "$tmp/pipe.jsonl")"
[ "$(grep -c '"distance":[0-9]' "$tmp/pipe.jsonl")" -ge 9 ] || fail "pipe: too few distances"
echo "cli touch: ok"
