#!/bin/sh
# hoikit interaction-fields: two 1 cm cubes 4 cm apart give rt/tr fields whose smallest
# distance is 4 cm; the file reads back through hoikit eval fields (zero error against
# itself); a frame without a mesh's pose, a bad mesh letter and an unknown file are
# bad input naming the file.
# Usage: cli_interaction_fields_test.sh HOIKIT TMPDIR
hoikit=$1
tmp=$2
. "$(dirname "$0")/cli_test_lib.sh"
rm -rf "$tmp" && mkdir -p "$tmp" || fail "cannot make $tmp"

cat >"$tmp/cube.ply" <<'PLY'
ply
format ascii 1.0
element vertex 8
property float x
property float y
property float z
element face 12
property list uchar int vertex_indices
end_header
0 0 0
0.01 0 0
0 0.01 0
0.01 0.01 0
0 0 0.01
0.01 0 0.01
0 0.01 0.01
0.01 0.01 0.01
3 0 2 3
3 0 3 1
3 4 5 7
3 4 7 6
3 0 1 5
3 0 5 4
3 2 7 3
3 2 6 7
3 0 4 6
3 0 6 2
3 1 3 7
3 1 7 5
PLY
cat >"$tmp/poses.csv" <<'CSV'
frame,mesh,tx,ty,tz,qw,qx,qy,qz
0,r,0,0,0,1,0,0,0
0,t,0.05,0,0,1,0,0,0
1,r,0,0,0,1,0,0,0
1,t,0.03,0,0,1,0,0,0
CSV
expect 0 "$hoikit" interaction-fields --right "$tmp/cube.ply" --tool "$tmp/cube.ply" \
  --poses "$tmp/poses.csv" --out "$tmp/fields.json" --json
tr -d ' \n' <"$tmp/out" | grep -Eq '"rt":\{"mean_m":[0-9.e-]*,"min_m":0\.0(2|1999)' ||
  fail "rt min distance: $(cat "$tmp/out")"
grep -q '"frames": 2' "$tmp/out" || fail "frames: $(cat "$tmp/out")"
expect 0 "$hoikit" eval fields --pred "$tmp/fields.json" --gt "$tmp/fields.json" --json
tr -d ' \n' <"$tmp/out" | grep -Eq '"rt":\{[^}]*"mean_distance_error_mm":0(\.0*)?[,}]' || fail "eval fields: $(cat "$tmp/out")"

printf 'frame,mesh,tx,ty,tz,qw,qx,qy,qz\n0,r,0,0,0,1,0,0,0\n' >"$tmp/missing.csv"
expect 3 "$hoikit" interaction-fields --right "$tmp/cube.ply" --tool "$tmp/cube.ply" \
  --poses "$tmp/missing.csv" --out "$tmp/f2.json"
grep -q 'missing.csv.*frame 0 has no pose for mesh t' "$tmp/err" || fail "missing pose: $(cat "$tmp/err")"
printf 'frame,mesh,tx,ty,tz,qw,qx,qy,qz\n0,x,0,0,0,1,0,0,0\n' >"$tmp/letter.csv"
expect 3 "$hoikit" interaction-fields --right "$tmp/cube.ply" --tool "$tmp/cube.ply" \
  --poses "$tmp/letter.csv" --out "$tmp/f2.json"
grep -q 'letter.csv:2: mesh' "$tmp/err" || fail "letter: $(cat "$tmp/err")"
expect 3 "$hoikit" interaction-fields --right "$tmp/nope.ply" --tool "$tmp/cube.ply" \
  --poses "$tmp/poses.csv" --out "$tmp/f2.json"
grep -q 'nope.ply' "$tmp/err" || fail "missing mesh: $(cat "$tmp/err")"
expect 2 "$hoikit" interaction-fields --right "$tmp/cube.ply" --poses "$tmp/poses.csv" \
  --out "$tmp/f2.json"
echo "cli interaction-fields: ok"
