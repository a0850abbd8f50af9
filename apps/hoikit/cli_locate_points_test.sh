#!/bin/sh
# hoikit locate-points: two cameras located from 12 surveyed points (one mislabelled
# point named), a camera without annotations fails alone (exit 3, the rig still
# written), a duplicate id and a missing column are bad input naming file and line.
# Usage: cli_locate_points_test.sh HOIKIT TMPDIR
hoikit=$1
tmp=$2
. "$(dirname "$0")/cli_test_lib.sh"
rm -rf "$tmp" && mkdir -p "$tmp/intrinsics" "$tmp/pixels" || fail "cannot make $tmp"

for cam in cam0 cam1 cam2; do
  cat >"$tmp/intrinsics/$cam.yaml" <<'YAML'
%YAML:1.0
---
image_width: 1280
image_height: 960
camera_model: opencv
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1000., 0., 640., 0., 1000., 480., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
YAML
done
# 12 points in a 0.4 m cube; cam0 at 1 m looking along +z, cam1 shifted and turned
# 0.1 rad about y. Points 105 and 106 swap labels in cam1.
/usr/bin/python3 - "$tmp" <<'PY' || fail "python"
import sys, math
tmp = sys.argv[1]
pts = [(100 + i, ((i * 37) % 11 / 10 - 0.5) * 0.4, ((i * 53) % 7 / 6 - 0.5) * 0.4,
        ((i * 29) % 5 / 4 - 0.5) * 0.4) for i in range(12)]
with open(f"{tmp}/world.csv", "w") as f:
    f.write("id,x,y,z\n")
    for p in pts:
        f.write("%d,%.9f,%.9f,%.9f\n" % p)
def project(p, a, t):
    x = math.cos(a) * p[1] + math.sin(a) * p[3] + t[0]
    y = p[2] + t[1]
    z = -math.sin(a) * p[1] + math.cos(a) * p[3] + t[2]
    return 1000 * x / z + 640, 1000 * y / z + 480
for cam, a, t, swap in (("cam0", 0.0, (0, 0, 1.0), False), ("cam1", 0.1, (0.1, 0, 1.2), True)):
    with open(f"{tmp}/pixels/{cam}.csv", "w") as f:
        f.write("id,u,v\n")
        for p in pts:
            i = p[0]
            if swap and i in (105, 106):
                i = 211 - i
            u, v = project(p, a, t)
            f.write("%d,%.4f,%.4f\n" % (i, u, v))
PY

# cam2 has intrinsics but no pixels: it fails, the others are written.
expect 3 "$hoikit" locate-points --points "$tmp/world.csv" --pixels "$tmp/pixels" \
  --intrinsics "$tmp/intrinsics" --out "$tmp/rig.yaml" --json
grep -q '"cam0"' "$tmp/out" || fail "cam0 not located"
grep -q '"cam1"' "$tmp/out" || fail "cam1 not located"
grep -q 'no annotations' "$tmp/err" || fail "cam2's failure not reported: $(cat "$tmp/err")"
tr -d ' \n' <"$tmp/out" | grep -q '"outlier_ids":\[105,106\]' || fail "mislabelled points not named"
grep -q 'cam_from_world' "$tmp/rig.yaml" || fail "rig.yaml without cam_from_world"
grep -q 'cam2' "$tmp/rig.yaml" && fail "cam2 in rig.yaml"

# Only the annotated cameras: exit 0, the table.
rm "$tmp/intrinsics/cam2.yaml"
expect 0 "$hoikit" locate-points --points "$tmp/world.csv" --pixels "$tmp/pixels" \
  --intrinsics "$tmp/intrinsics" --out "$tmp/rig.yaml"
grep -q 'cam1 residuals' "$tmp/out" || fail "no residual table"

# A duplicate id names the file and line.
sed -n '1,4p' "$tmp/world.csv" >"$tmp/dup.csv"
sed -n '2p' "$tmp/world.csv" >>"$tmp/dup.csv"
expect 3 "$hoikit" locate-points --points "$tmp/dup.csv" --pixels "$tmp/pixels" \
  --intrinsics "$tmp/intrinsics" --out "$tmp/rig2.yaml"
grep -q 'dup.csv:5: id: duplicate point id 100' "$tmp/err" || fail "duplicate: $(cat "$tmp/err")"
# Too few points: every camera fails, nothing written.
expect 3 "$hoikit" locate-points --points "$tmp/world.csv" --pixels "$tmp/pixels" \
  --intrinsics "$tmp/intrinsics" --out "$tmp/rig2.yaml" --min-points 13
[ -e "$tmp/rig2.yaml" ] && fail "a rig written without a located camera"
grep -q 'no camera could be located' "$tmp/err" || fail "none located: $(cat "$tmp/err")"
# A missing column.
printf 'id,x,y\n1,0,0\n' >"$tmp/bad.csv"
expect 3 "$hoikit" locate-points --points "$tmp/bad.csv" --pixels "$tmp/pixels" \
  --intrinsics "$tmp/intrinsics" --out "$tmp/rig2.yaml"
grep -q 'bad.csv:1' "$tmp/err" || fail "missing column: $(cat "$tmp/err")"
expect 2 "$hoikit" locate-points --points "$tmp/world.csv" --pixels "$tmp/pixels" \
  --intrinsics "$tmp/intrinsics" --out "$tmp/rig2.yaml" --threshold 0
echo "cli locate-points: ok"
