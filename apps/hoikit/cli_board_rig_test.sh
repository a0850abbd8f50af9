#!/bin/sh
# CLI test of the shared-board workflow: `hoikit simulate board-rig`
# (determinism), `hoikit calibrate --images` on it as a user would run it, `hoikit
# compare --rig --truth`, and the bad-input rules: a corrupt image is named and
# skipped, a camera with fewer than 5 usable views fails alone with exit code 3 while
# the others are written, and a board size that never matches gives a hint.
# Usage: cli_board_rig_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"
small="--cameras 3 --width 640 --height 360 --views 15"
board="--board chessboard:9x6:0.03"

expect 0 "$hoikit" simulate board-rig --help
grep -q -- "--cameras" "$tmp/out" || fail "--help lacks --cameras"
expect 2 "$hoikit" simulate board-rig --out "$tmp/a" --cameras 1
# Same seed twice (a tiny world): identical files.
tiny="--cameras 2 --width 320 --height 180 --views 3"
expect 0 "$hoikit" simulate --quiet board-rig --out "$tmp/t1" $tiny
expect 0 "$hoikit" simulate --quiet board-rig --out "$tmp/t2" $tiny
diff -r "$tmp/t1" "$tmp/t2" >/dev/null || fail "same seed, different files"
expect 2 "$hoikit" simulate --quiet board-rig --out "$tmp/t1" $tiny
expect 0 "$hoikit" simulate --quiet board-rig --out "$tmp/t1" $tiny --seed 2 --force
cmp -s "$tmp/t1/images/cam1/001.png" "$tmp/t2/images/cam1/001.png" &&
  fail "seed 2 gave the same image"
rm -rf "$tmp/t1" "$tmp/t2"
expect 0 "$hoikit" simulate --quiet board-rig --out "$tmp/w" $small
for f in board_rig.yaml images/cam0/000.png images/cam2/014.png ground_truth/rig.yaml \
  ground_truth/intrinsics/cam1.yaml ground_truth/board_poses.yaml \
  ground_truth/visibility.csv; do
  [ -s "$tmp/w/$f" ] || fail "missing $f"
done

# The user's run: three folders, the rig YAML, and the comparison.
w="$tmp/w"
expect 0 "$hoikit" calibrate --images cam0="$w/images/cam0" --images cam1="$w/images/cam1" \
  --images cam2="$w/images/cam2" $board --out "$w/results/rig.yaml" --json
grep -q '"extrinsics"' "$tmp/out" || fail "calibrate --json lacks extrinsics"
grep -q "cam_from_ref" "$w/results/rig.yaml" || fail "rig.yaml lacks cam_from_ref"
expect 0 "$hoikit" compare --rig "$w/results/rig.yaml" --truth "$w/ground_truth/rig.yaml" --json
grep -q '"reference": "cam0"' "$tmp/out" || fail "compare --json lacks the reference"
grep -q '"rot_err_deg"' "$tmp/out" || fail "compare --json lacks rot_err_deg"
expect 0 "$hoikit" compare "$w"
grep -q "relative to camera cam0" "$tmp/out" || fail "compare DIR did not compare the rig"
expect 2 "$hoikit" compare --rig "$w/results/rig.yaml"

# Bad input, on the views with the whole board in view (partial boards are slow to
# reject). c0: cam0's plus a truncated image; c1: cam1's; few: three of the views
# placed close to cam2 (large enough to be found at this size).
mkdir -p "$tmp/c0" "$tmp/c1" "$tmp/few"
pick() {  # pick CAMERA N DIR [TARGET]: copy N images whose board is whole in view
  for m in $(awk -F, -v c="$1" -v t="${4:-}" '$2 == c && $5 == 1 && (t == "" || $3 == t) \
    { print $1 }' "$w/ground_truth/visibility.csv" | head -n "$2"); do
    cp "$w/images/$1/$m.png" "$3/"
  done
}
pick cam0 100 "$tmp/c0"
pick cam1 100 "$tmp/c1"
pick cam2 3 "$tmp/few" cam2
head -c 3000 "$w/images/cam0/000.png" >"$tmp/c0/900_truncated.png"
[ "$(ls "$tmp/few" | wc -l)" -eq 3 ] || fail "could not pick three views of cam2"
expect 3 "$hoikit" calibrate --images c0="$tmp/c0" --images c1="$tmp/c1" \
  --images few="$tmp/few" $board --out "$tmp/bad/rig.yaml"
grep -q "900_truncated.png" "$tmp/out" || fail "the truncated image is not named"
grep -q "camera few: .*at least 5" "$tmp/err" || { cat "$tmp/err"; fail "no clear message for few"; }
[ -s "$tmp/bad/rig.yaml" ] || fail "the other cameras' rig was not written"
grep -q "c1:" "$tmp/bad/rig.yaml" || fail "c1 missing from the rig"
grep -q "few:" "$tmp/bad/rig.yaml" && fail "the failed camera is in the rig"
# Two cameras of which one fails: no rig, but the good camera's intrinsics are written.
expect 3 "$hoikit" calibrate --images c1="$tmp/c1" --images few="$tmp/few" $board \
  --out "$tmp/bad2/rig.yaml"
[ -s "$tmp/bad2/rig_c1.yaml" ] || fail "c1's intrinsics were not written"
# A board size that does not match (it may match a part of the board in a view or
# two): a hint about COLSxROWS, exit 3.
expect 3 "$hoikit" calibrate --images c1="$tmp/c1" --board chessboard:8x6:0.03 \
  --out "$tmp/bad3/c1.yaml"
grep -q "wrong COLSxROWS" "$tmp/err" || { cat "$tmp/err"; fail "no board-size hint"; }
rm -rf "$tmp"
echo "cli board-rig: ok"
