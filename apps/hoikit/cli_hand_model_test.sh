#!/bin/sh
# CLI test of `hoikit hand-model make-standin | info` and of model files the reader
# refuses: a missing file, a file that is not a model, a truncated one (each exit 3,
# naming the file). (`hand-model import` is tested by
# tools/mano/import_mano_test.py.)
# Usage: cli_hand_model_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" hand-model make-standin --out "$tmp/right.hkm" --json
grep -q '"origin":"stand-in"' "$tmp/out" || fail "make-standin: not a stand-in"
grep -q '"vertices":413' "$tmp/out" || fail "make-standin: vertex count"
grep -q '"closed":true' "$tmp/out" || fail "make-standin: the stand-in is not closed"
expect 0 "$hoikit" hand-model make-standin --out "$tmp/left.hkm" --side left
grep -q "left hand" "$tmp/out" || fail "make-standin --side left: not a left hand"
grep -q "not MANO" "$tmp/out" || fail "make-standin: the licence line is missing"
expect 2 "$hoikit" hand-model make-standin --out "$tmp/x.hkm" --side middle
grep -q "side middle" "$tmp/err" || fail "bad --side not named"

expect 0 "$hoikit" hand-model info "$tmp/right.hkm"
grep -q "413 vertices, 822 faces (closed)" "$tmp/out" || fail "info: sizes"
grep -q "fingertip vertices" "$tmp/out" || fail "info: tips"
expect 0 "$hoikit" hand-model info "$tmp/left.hkm" --json
grep -q '"side":"left"' "$tmp/out" || fail "info --json: side"

expect 3 "$hoikit" hand-model info "$tmp/missing.hkm"
grep -q "$tmp/missing.hkm" "$tmp/err" || fail "missing file not named"
printf 'v 0 0 0\n' >"$tmp/mesh.obj"
expect 3 "$hoikit" hand-model info "$tmp/mesh.obj"
grep -q "$tmp/mesh.obj: not a hoikit hand mesh model" "$tmp/err" || fail "wrong magic"
head -c 5000 "$tmp/right.hkm" >"$tmp/short.hkm"
expect 3 "$hoikit" hand-model info "$tmp/short.hkm"
grep -q "$tmp/short.hkm: .*the file ends at byte 5000" "$tmp/err" || fail "truncated"
expect 2 "$hoikit" hand-model
echo "cli hand-model: ok"
