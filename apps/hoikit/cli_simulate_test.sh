#!/bin/sh
# CLI test of `hoikit simulate box`: exact exit codes for bad input, and
# byte-identical sessions for the same seed. Usage: cli_simulate_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"
small="--width 160 --height 90 --steps 2 --calib-views 2"

expect 0 "$hoikit" simulate box --help
grep -q -- "--noise-px" "$tmp/out" || { echo "FAIL: --help lacks --noise-px"; exit 1; }
# Unknown option: usage on stderr, exit 2.
expect 2 "$hoikit" simulate box --out "$tmp/a" --frobnicate
grep -q "Usage" "$tmp/err" || { echo "FAIL: no usage for an unknown option"; exit 1; }
# Missing --out: usage, exit 2.
expect 2 "$hoikit" simulate box
# Out-of-range value: exit 2.
expect 2 "$hoikit" simulate box --out "$tmp/a" --width 10
# Non-empty folder without --force: one line, exit 2.
mkdir -p "$tmp/full"
echo x >"$tmp/full/notes.txt"
expect 2 "$hoikit" simulate box --out "$tmp/full" $small
[ "$(wc -l <"$tmp/err")" -eq 1 ] || { echo "FAIL: not one line:"; cat "$tmp/err"; exit 1; }
grep -q -- "--force" "$tmp/err" || { echo "FAIL: no hint about --force"; exit 1; }
# Unwritable path (a folder under a regular file): one line, exit 4.
echo x >"$tmp/plainfile"
expect 4 "$hoikit" simulate box --out "$tmp/plainfile/session" $small
[ "$(wc -l <"$tmp/err")" -eq 1 ] || { echo "FAIL: not one line:"; cat "$tmp/err"; exit 1; }
# A small session, twice with the same seed: identical files.
expect 0 "$hoikit" simulate --quiet box --out "$tmp/s1" $small
expect 0 "$hoikit" simulate --quiet box --out "$tmp/s2" $small
diff -r "$tmp/s1" "$tmp/s2" >/dev/null || { echo "FAIL: same seed, different files"; exit 1; }
for f in session.yaml markers/box.csv capture/forces.csv capture/step_001/front.png \
  calib/left/001.png ground_truth/rig.yaml ground_truth/mass_properties.yaml \
  ground_truth/capture/step_000/top.csv ground_truth/calib/right/000.csv; do
  [ -s "$tmp/s1/$f" ] || { echo "FAIL: missing $f"; exit 1; }
done
# --force over an earlier session replaces it; a different seed changes the images.
expect 0 "$hoikit" simulate --quiet box --out "$tmp/s2" $small --seed 2 --force
cmp -s "$tmp/s1/capture/step_001/front.png" "$tmp/s2/capture/step_001/front.png" &&
  { echo "FAIL: seed 2 gave the same image"; exit 1; }
rm -rf "$tmp"
echo "cli simulate box: ok"
