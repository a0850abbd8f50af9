#!/bin/sh
# CLI test of `hoikit range` on bad input: malformed lines are reported with
# their line number and skipped, NaN / infinite / negative coordinates are rejected,
# and a frame with fewer than three usable palm keypoints gets no distance and says
# why; `hoikit range calibrate` learns the detector bias from known-distance frames.
# Usage: cli_range_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

"$hoikit" simulate hands-mono --out "$tmp/s" --subjects 1 --frames-per-distance 1 \
  --distances-cm 30,60 --fit-frames 120 --calibration-frames 40 >/dev/null ||
  fail "simulate hands-mono"
"$hoikit" range calibrate --camera "$tmp/s/camera.yaml" \
  --keypoints "$tmp/s/keypoints/calibration_s0.jsonl" --distance 0.40 \
  --fit-keypoints "$tmp/s/keypoints/fit.jsonl" --fit-truth "$tmp/s/ground_truth/fit.jsonl" \
  --device 0,4.01,12.03 --out "$tmp/cal.json" --json >"$tmp/cal_out" ||
  fail "range calibrate"
grep -q '"contraction_px"' "$tmp/cal_out" || fail "calibrate reports no detector bias"
grep -q '"detector_contraction_px"' "$tmp/cal.json" || fail "calibration lacks the bias"
grep -q '"detector_bias_source": *"fit"' "$tmp/cal.json" ||
  fail "calibration does not say where the bias came from"

# A stream: a good frame (line 1), not JSON (2), a negative coordinate (3), NaN (4),
# an infinite coordinate (5), a frame with only the wrist and the index MCP (6), and
# the good frame again (7).
good=$(head -n 1 "$tmp/s/keypoints/test.jsonl")
first=$(printf '%s' "$good" | sed 's/.*"keypoints":\[\[\([-0-9.e]*\),.*/\1/')
{
  echo "$good"
  echo "{not json"
  printf '%s\n' "$good" | sed "s/\\[\\[$first,/[[-$first,/"
  printf '%s\n' "$good" | sed "s/\\[\\[$first,/[[NaN,/"
  printf '%s\n' "$good" | sed "s/\\[\\[$first,/[[1e400,/"
  printf '{"frame":99,"camera":"phone","t":3.3,"hands":[{"side":"right","score":0.9,'
  printf '"keypoints":[[600,500,0.9],null,null,null,null,[620,420,0.9],%snull]}]}\n' \
    "$(printf 'null,%.0s' $(seq 1 14))"
  echo "$good"
} >"$tmp/stream.jsonl"

"$hoikit" range --camera "$tmp/s/camera.yaml" --calibration "$tmp/cal.json" \
  --keypoints - --no-filter <"$tmp/stream.jsonl" >"$tmp/out" 2>"$tmp/err" ||
  fail "range exited non-zero: $(cat "$tmp/err")"
for n in 2 3 4 5; do
  grep -q "stdin:$n: .*line skipped" "$tmp/err" ||
    fail "line $n not reported with its number: $(cat "$tmp/err")"
done
grep -q "negative" "$tmp/err" || fail "negative coordinate not named: $(cat "$tmp/err")"
[ "$(wc -l <"$tmp/out")" -eq 3 ] || fail "expected 3 output lines: $(cat "$tmp/out")"
sed -n 1p "$tmp/out" | grep -q '"distance":0\.[0-9]' || fail "no distance: $(sed -n 1p "$tmp/out")"
sed -n 1p "$tmp/out" | grep -q '"carried_by":\[0,5,9,13,17\]' ||
  fail "no keypoints carrying the estimate: $(sed -n 1p "$tmp/out")"
sed -n 2p "$tmp/out" | grep -q '"distance":null' || fail "frame 99 has a distance"
sed -n 2p "$tmp/out" | grep -q '"reason":"too_few_keypoints"' ||
  fail "frame 99 does not say why: $(sed -n 2p "$tmp/out")"
sed -n 2p "$tmp/out" | grep -q 'fewer than 3 usable palm keypoints' ||
  fail "frame 99 has no message"
grep -q "3 frames, 2 with a distance, 4 lines skipped" "$tmp/err" ||
  fail "summary: $(cat "$tmp/err")"

# range eval: the bias per environment and its source, the limit on each model's frames.
"$hoikit" range eval "$tmp/s" --detector-bias online >"$tmp/eval" ||
  fail "range eval --detector-bias online"
grep -Eq "correction outdoor \((online|none)\)" "$tmp/eval" || fail "no online bias: $(head -4 "$tmp/eval")"
grep -q "Against the limit on each model's own frames" "$tmp/eval" || fail "no limit table"
grep -q "Coverage: hoikit ranged" "$tmp/eval" || fail "no coverage line"
"$hoikit" range eval "$tmp/s" --detector-bias sometimes >/dev/null 2>&1
[ $? -eq 2 ] || fail "a bad --detector-bias is not a usage error"
echo "ok"
