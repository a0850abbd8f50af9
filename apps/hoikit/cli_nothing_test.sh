#!/bin/sh
# CLI test of commands that would have nothing to show: compare on a session without
# results says what is missing and which command makes it (exit 3, no table of
# dashes); hands triangulate that triangulates no point says why with the counts
# (exit 3) and writes no keypoints3d.jsonl.
# Usage: cli_nothing_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" simulate box --quiet --out "$tmp/box" --width 320 --height 180 \
  --steps 1 --calib-views 1
expect 3 "$hoikit" compare "$tmp/box"
err_has "nothing to compare: the session has no results"
err_has "results/rig.yaml"
err_has "hoikit run $tmp/box"
[ ! -s "$tmp/out" ] || fail "compare printed a table without results: $(cat "$tmp/out")"

expect 0 "$hoikit" simulate --quiet hands-multiview --out "$tmp/mv" --frames 10 --cameras 3
# Every keypoint scored below the minimum: no view of any point is used.
expect 3 "$hoikit" hands triangulate --quiet "$tmp/mv" --min-score 2
err_has "no point triangulated: of "
err_has "rows synchronised by timestamps"
[ ! -e "$tmp/mv/hands/keypoints3d.jsonl" ] || fail "triangulate wrote an empty result"
# One camera's keypoints only: every point has fewer than two views.
mkdir -p "$tmp/one"
cp "$tmp/mv/keypoints/cam00.jsonl" "$tmp/one/"
: >"$tmp/one/cam01.jsonl"
: >"$tmp/one/cam02.jsonl"
expect 3 "$hoikit" hands triangulate --quiet "$tmp/mv" --keypoints "$tmp/one"
err_has "no point triangulated: of "
err_has "had fewer than two views and 0 no consensus of two views"
[ ! -e "$tmp/mv/hands/keypoints3d.jsonl" ] || fail "triangulate wrote an empty result"
# The same session as it is still triangulates.
expect 0 "$hoikit" hands triangulate --quiet "$tmp/mv"
[ -s "$tmp/mv/hands/keypoints3d.jsonl" ] || fail "triangulate wrote nothing"
echo "cli nothing: ok"
