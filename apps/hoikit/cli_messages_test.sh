#!/bin/sh
# CLI test of what people read: option-range errors say the option as typed with its
# limit ("--max-hands: must be at least 1, got 0"), never a 309-digit number; the
# common flags (--threads, -q, -v) work after a subcommand and are in its --help;
# normal output names its sources instead of internal labels.
# Usage: cli_messages_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

no_long_numbers() {
  if grep -Eq '[0-9]{20,}' "$tmp/err"; then fail "a huge number in: $(cat "$tmp/err")"; fi
}

expect 2 "$hoikit" hands detect --image x.jpg --max-hands 0
grep -q -- "--max-hands: must be at least 1, got 0" "$tmp/err" || fail "max-hands: $(cat "$tmp/err")"
no_long_numbers
expect 2 "$hoikit" demo --threads -1
grep -q -- "--threads: must be at least 0, got -1" "$tmp/err" || fail "threads: $(cat "$tmp/err")"
no_long_numbers
expect 2 "$hoikit" simulate box --out "$tmp/b" --width 10
grep -q -- "--width: must be from 64 to 8192, got 10" "$tmp/err" || fail "width: $(cat "$tmp/err")"
expect 2 "$hoikit" range --hover -0.5
grep -q -- "--hover: must be greater than 0, got -0.5" "$tmp/err" || fail "hover: $(cat "$tmp/err")"
no_long_numbers

# The common flags after the subcommand, and in its help.
for sub in "hands detect" "simulate box" "eval hand" "range calibrate"; do
  # shellcheck disable=SC2086
  expect 0 "$hoikit" $sub --help
  for flag in --threads --quiet --verbose; do
    grep -q -- "$flag" "$tmp/out" || fail "$sub --help does not list $flag"
  done
done
# (a missing file, so the command fails after parsing: not with the usage code 2)
"$hoikit" eval hand --pred "$tmp/missing.json" --gt "$tmp/missing.json" --threads 1 -q \
  >"$tmp/out" 2>"$tmp/err"
[ $? -ne 2 ] || fail "flags after the subcommand refused: $(cat "$tmp/err")"

# Defaults and units in the help.
expect 0 "$hoikit" range --help
grep -q -- "--hover FLOAT:>0=0.6" "$tmp/out" || fail "range --hover default: $(grep -- --hover "$tmp/out")"
grep -q -- "--press FLOAT:>0=0.3" "$tmp/out" || fail "range --press default"
if grep -q "seed 0" "$tmp/out"; then fail "range --help speaks of seeds"; fi
expect 0 "$hoikit" --help
if grep -q "seed 0" "$tmp/out"; then fail "hoikit --help speaks of seeds"; fi
echo "cli messages: ok"
