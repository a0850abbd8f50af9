#!/bin/sh
# CLI test of `hoikit dataset export` / `check` on a 20-step box session of the default
# seed (small images to stay fast), tracked with its true rig: plain Python
# (cli_dataset_check.py) reads the export back and finds the 20 samples' poses equal
# to results/ and their inertial labels equal to the ground truth in each step's
# frames. Then: re-exporting copies nothing, a second session extends the export, a
# changed file is found by `check` and refuses an extension (exit 3), two sessions of
# one name and a folder that is not an export are refused (exit 3).
# Usage: cli_dataset_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
here=$(dirname "$0")
rm -rf "$tmp"
mkdir -p "$tmp"
. "$here/cli_test_lib.sh"

expect 0 "$hoikit" dataset export --help
grep -q -- "--truth" "$tmp/out" || fail "--help lacks --truth"
expect 2 "$hoikit" dataset export
expect 0 "$hoikit" simulate --quiet box --out "$tmp/box1" --width 640 --height 360 \
  --calib-views 1
expect 0 "$hoikit" track --quiet "$tmp/box1" --rig "$tmp/box1/ground_truth/rig.yaml"
expect 0 "$hoikit" dataset export "$tmp/box1" --out "$tmp/d"
grep -q "box1 *new *20 samples" "$tmp/out" || fail "export: $(cat "$tmp/out")"
/usr/bin/python3 "$here/cli_dataset_check.py" "$tmp/d" "$tmp/box1" 20 >"$tmp/py" 2>&1 ||
  fail "$(cat "$tmp/py")"
grep -q "dataset check: ok" "$tmp/py" || fail "$(cat "$tmp/py")"
expect 0 "$hoikit" dataset check "$tmp/d"

# Again: nothing to copy. A second session extends the export.
expect 0 "$hoikit" dataset export "$tmp/box1" --out "$tmp/d" --json
grep -q '"files_copied": 0' "$tmp/out" || fail "re-export copied: $(cat "$tmp/out")"
grep -q '"status": "unchanged"' "$tmp/out" || fail "re-export: $(cat "$tmp/out")"
cp -r "$tmp/box1" "$tmp/box2"
expect 0 "$hoikit" dataset export "$tmp/box2" --out "$tmp/d" --json
grep -q '"samples_total": 40' "$tmp/out" || fail "extension: $(cat "$tmp/out")"
[ "$(wc -l <"$tmp/d/index.jsonl")" -eq 40 ] || fail "index has not 40 lines"

# A changed file: check names it (exit 3), and the export refuses to extend it.
printf 'x' >>"$tmp/d/box1/capture/forces.csv"
expect 3 "$hoikit" dataset check "$tmp/d"
grep -q "box1/capture/forces.csv: sha256 differs" "$tmp/out" || fail "check: $(cat "$tmp/out")"
expect 3 "$hoikit" dataset export "$tmp/box2" --out "$tmp/d"
grep -q "differs from its manifest" "$tmp/err" || fail "tampered export: $(cat "$tmp/err")"

# Bad input: two sessions of one name, an output folder that is not an export.
mkdir -p "$tmp/other/box1"
expect 3 "$hoikit" dataset export "$tmp/box1" "$tmp/other/box1" --out "$tmp/e"
grep -q "two sessions named 'box1'" "$tmp/err" || fail "same names: $(cat "$tmp/err")"
[ ! -e "$tmp/e" ] || fail "a refused export wrote $tmp/e"
expect 3 "$hoikit" dataset export "$tmp/box1" --out "$tmp/box2"
grep -q "neither empty nor a dataset export" "$tmp/err" || fail "not an export: $(cat "$tmp/err")"
rm -rf "$tmp"
echo "cli dataset: ok"
