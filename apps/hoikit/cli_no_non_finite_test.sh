#!/bin/sh
# No NaN ever written (docs/fuzzing.md): runs hoikit's main stages on small synthetic
# sessions (the box session through run, compare, mass, physics and report; multi-view
# hands through triangulation and the hand fit; monocular ranging; handover; object
# registration) and scans every file they wrote with cli_scan_non_finite.py. Then checks
# that the scan itself fails on planted NaN / infinity in a CSV, a JSON line and a binary
# PLY. Usage: cli_no_non_finite_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
scan="python3 $(dirname "$0")/cli_scan_non_finite.py"
rm -rf "$tmp"
mkdir -p "$tmp/out_files"
. "$(dirname "$0")/cli_test_lib.sh"
s=$tmp/out_files

expect 0 "$hoikit" simulate -q box --out "$s/box" --width 640 --height 360 --steps 3 \
  --calib-views 8
expect 0 "$hoikit" run -q "$s/box"
"$hoikit" compare -q --json "$s/box" > "$s/box/compare.json" || fail "compare failed"
expect 0 "$hoikit" mass -q "$s/box"
expect 0 "$hoikit" physics -q "$s/box"
expect 0 "$hoikit" report -q "$s/box"

expect 0 "$hoikit" simulate -q hands-multiview --out "$s/hands" --frames 12 --cameras 6
expect 0 "$hoikit" hands triangulate -q "$s/hands"
expect 0 "$hoikit" hands fit -q "$s/hands"

expect 0 "$hoikit" simulate -q hands-mono --out "$s/mono" --subjects 1 --frames-per-distance 2
"$hoikit" range eval -q --json "$s/mono" > "$s/mono/eval.json" || fail "range eval failed"

expect 0 "$hoikit" simulate -q handover --out "$s/handover" --sequences 1 --fps 5
expect 0 "$hoikit" handover -q "$s/handover"

expect 0 "$hoikit" simulate -q object-markers --out "$s/object"
expect 0 "$hoikit" object register -q --markers "$s/object/markers.csv" \
  --mesh "$s/object/object.ply" --out "$s/object/pose.yaml"

expect 0 $scan "$s"
cat "$tmp/out"
grep -q "scanned .* csv.* jsonl.* ply.* yaml" "$tmp/out" || fail "the scan missed file kinds"

# The scan finds what it is for.
mkdir -p "$tmp/planted"
printf 'step,x\n0,0.25\n1,nan\n' > "$tmp/planted/a.csv"
expect 1 $scan "$tmp/planted"
grep -q "a.csv:3: nan" "$tmp/out" || fail "the scan missed nan in a CSV"
rm "$tmp/planted/a.csv"
printf '{"t": 0.5}\n{"t": -Infinity}\n' > "$tmp/planted/b.jsonl"
expect 1 $scan "$tmp/planted"
grep -q "b.jsonl:2" "$tmp/out" || fail "the scan missed -Infinity in JSON lines"
rm "$tmp/planted/b.jsonl"
python3 -c "
import struct, sys
header = b'ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty double y\nend_header\n'
open(sys.argv[1], 'wb').write(header + struct.pack('<fdfd', 1.0, 2.0, 3.0, float('nan')))
" "$tmp/planted/c.ply"
expect 1 $scan "$tmp/planted"
grep -q "c.ply: non-finite nan" "$tmp/out" || fail "the scan missed NaN in a binary PLY"
rm -rf "$tmp"
echo "cli no non-finite: ok"
