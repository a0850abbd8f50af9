#!/bin/sh
# CLI test of `hoikit run` on a small synthetic session: exit 0 when every stage did
# all of its work; exit 3 when the track finds no object pose at a step (here a step
# whose images are all missing), which `hoikit track` alone reports on stderr with
# exit 0. Usage: cli_run_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" simulate --quiet box --out "$tmp/s" --width 640 --height 360 \
  --steps 3 --calib-views 8
cp -r "$tmp/s" "$tmp/gap"
expect 0 "$hoikit" run --quiet "$tmp/s"
grep -q "object: 3/3 steps tracked" "$tmp/out" || fail "run did not track every step"
grep -q "^run: " "$tmp/out" || fail "run did not print its time"

rm "$tmp"/gap/capture/step_001/*.png
expect 3 "$hoikit" run --quiet --json "$tmp/gap"
grep -q '"steps_without_pose": \[' "$tmp/out" || fail "run --json lacks the track"
expect 0 "$hoikit" track --quiet "$tmp/gap"
grep -q "no pose: 1" "$tmp/out" || fail "track does not list step 1"
grep -q "the object has no pose at 1 of 3 steps" "$tmp/err" ||
  fail "track does not report the step without a pose"
rm -rf "$tmp"
echo "cli run: ok"
