#!/bin/sh
# CLI test of `hoikit hands detect --images` on the real photographs of tests/data/hands:
# every line names its image and carries no capture time, and --draw writes one drawing
# per input even when two inputs share a stem (x.jpg, x.png). Prints "skipped: ..." when
# the hand models have not been made (make models).
# Usage: cli_hands_detect_test.sh HOIKIT TMPDIR PHOTO
set -u
hoikit=$1
tmp=$2
photo=$3
rm -rf "$tmp"
mkdir -p "$tmp/in"
. "$(dirname "$0")/cli_test_lib.sh"

cp "$photo" "$tmp/in/x.jpg"
# The same photo as PNG (the drawing of a first run; any decodable PNG with the same
# stem will do).
"$hoikit" hands detect --image "$tmp/in/x.jpg" --draw "$tmp/first" --out "$tmp/first.jsonl" \
  >"$tmp/out" 2>"$tmp/err"
rc=$?
if grep -q "hand model not found" "$tmp/err"; then
  echo "skipped: hand model not found"
  exit 0
fi
[ "$rc" -eq 0 ] || fail "hands detect --image exited $rc: $(cat "$tmp/err")"
cp "$tmp/first/x.png" "$tmp/in/x.png"

expect 0 "$hoikit" hands detect --images "$tmp/in" --draw "$tmp/draw" --out "$tmp/k.jsonl"
[ -f "$tmp/draw/x_jpg.png" ] || fail "no drawing x_jpg.png: $(ls "$tmp/draw")"
[ -f "$tmp/draw/x_png.png" ] || fail "no drawing x_png.png: $(ls "$tmp/draw")"
[ "$(wc -l <"$tmp/k.jsonl")" -eq 2 ] || fail "expected 2 lines: $(cat "$tmp/k.jsonl")"
grep -q "\"image\":\"$tmp/in/x.jpg\"" "$tmp/k.jsonl" || fail "x.jpg not named"
grep -q "\"image\":\"$tmp/in/x.png\"" "$tmp/k.jsonl" || fail "x.png not named"
if grep -q '"t":' "$tmp/k.jsonl"; then fail "still images got a time"; fi

# The same on stdout, line by line.
expect 0 "$hoikit" hands detect --images "$tmp/in"
grep -q "\"image\":\"$tmp/in/x.jpg\"" "$tmp/out" || fail "stdout: x.jpg not named"
if grep -q '"t":' "$tmp/out"; then fail "stdout: still images got a time"; fi
echo "cli hands detect: ok"
