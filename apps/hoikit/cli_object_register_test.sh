#!/bin/sh
# hoikit object register against the truth of hoikit simulate object-markers: noiseless
# markers on the irregular blob give the exact pose without an initial pose; with
# 0.5 mm noise the error is within 3 of the reported 1 sigma; the symmetric box reports
# its three half-turns as alternatives, the truth among the four; --init refines; four
# markers leave the pose undetermined (exit 3); an open mesh and markers far from the
# surface are bad input naming the file.
# Usage: cli_object_register_test.sh HOIKIT TMPDIR
hoikit=$1
tmp=$2
. "$(dirname "$0")/cli_test_lib.sh"
rm -rf "$tmp" && mkdir -p "$tmp" || fail "cannot make $tmp"

# check.py RESULT.json TRUTH.yaml MAX_DEG MAX_MM [sigmas]: the JSON's pose (or the
# alternative nearest the truth) within MAX_DEG of the truth's rotation and MAX_MM of
# its translation (where the body's origin is in the object frame), or within `sigmas`
# times the reported 1 sigma of each when given.
cat >"$tmp/check.py" <<'PY'
import json, re, sys
import numpy as np
result = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
data = re.search(r"step_000:.*?data:\s*\[([^\]]*)\]", text, re.S).group(1)
truth = np.array([float(x) for x in data.replace("\n", " ").split(",")]).reshape(4, 4)
max_deg, max_mm = float(sys.argv[3]), float(sys.argv[4])
if len(sys.argv) > 5:
    k = float(sys.argv[5])
    max_deg = k * result["rotation_sigma_deg"]
    max_mm = k * result["translation_sigma_mm"]
def errors(m):
    m = np.array(m).reshape(4, 4)
    r = m[:3, :3].T @ truth[:3, :3]
    angle = np.degrees(np.arccos(np.clip((np.trace(r) - 1) / 2, -1, 1)))
    return angle, 1e3 * np.linalg.norm(m[:3, 3] - truth[:3, 3])
poses = [result["object_from_body"]] + [a["object_from_body"] for a in result["alternatives"]]
angle, mm = min(errors(p) for p in poses)
if not (angle < max_deg and mm < max_mm):
    sys.exit("error %.4f deg / %.4f mm above %.4f deg / %.4f mm" % (angle, mm, max_deg, max_mm))
print("error %.4f deg / %.4f mm" % (angle, mm))
PY
check() { /usr/bin/python3 "$tmp/check.py" "$@" || fail "pose against the truth ($*)"; }

# Noiseless blob, no initial pose: exact, not ambiguous.
expect 0 "$hoikit" simulate object-markers --out "$tmp/blob0" --shape blob --noise 0 --seed 3
expect 0 "$hoikit" object register --markers "$tmp/blob0/markers.csv" \
  --mesh "$tmp/blob0/object.ply" --out "$tmp/blob0/pose.yaml" --json
cp "$tmp/out" "$tmp/blob0.json"
check "$tmp/blob0.json" "$tmp/blob0/truth.yaml" 0.01 0.01
grep -q '"ambiguous": false' "$tmp/blob0.json" || fail "noiseless blob reported ambiguous"
grep -q 'object_from_body' "$tmp/blob0/pose.yaml" || fail "no pose written"

# 0.5 mm noise: within 3 sigma; the table names every marker.
expect 0 "$hoikit" simulate object-markers --out "$tmp/blob" --shape blob --seed 5
expect 0 "$hoikit" object register --markers "$tmp/blob/markers.csv" \
  --mesh "$tmp/blob/object.ply" --json
cp "$tmp/out" "$tmp/blob.json"
check "$tmp/blob.json" "$tmp/blob/truth.yaml" 0 0 3
expect 0 "$hoikit" object register --markers "$tmp/blob/markers.csv" \
  --mesh "$tmp/blob/object.ply"
grep -q "1 sigma: rotation" "$tmp/out" || fail "no 1 sigma in the table"
[ "$(grep -c -E '^ +[0-9]+ +-?[0-9.]+ +(inside|outside) ' "$tmp/out")" -eq 14 ] ||
  fail "not 14 marker rows: $(cat "$tmp/out")"

# --init from the truth refines in place.
expect 0 "$hoikit" object register --markers "$tmp/blob/markers.csv" \
  --mesh "$tmp/blob/object.ply" --init "$tmp/blob/truth.yaml" --json
grep -q '"from_init": true' "$tmp/out" || fail "--init not used"
cp "$tmp/out" "$tmp/init.json"
check "$tmp/init.json" "$tmp/blob/truth.yaml" 0 0 3

# The symmetric box: three alternatives, the truth among the four poses.
expect 0 "$hoikit" simulate object-markers --out "$tmp/box" --shape box --noise 0 --seed 4
expect 0 "$hoikit" object register --markers "$tmp/box/markers.csv" \
  --mesh "$tmp/box/object.ply" --json
cp "$tmp/out" "$tmp/box.json"
err_has "ambiguous: 3 other poses"
check "$tmp/box.json" "$tmp/box/truth.yaml" 0.01 0.01

# Four markers cannot fix six degrees of freedom.
expect 0 "$hoikit" simulate object-markers --out "$tmp/four" --markers 4 --seed 6
expect 3 "$hoikit" object register --markers "$tmp/four/markers.csv" \
  --mesh "$tmp/four/object.ply"
err_has "not determined"

# Markers ten times too far out: no start keeps them near the surface.
/usr/bin/python3 - "$tmp/blob/markers.csv" "$tmp/far.csv" <<'PY' || fail "python"
import sys
rows = [r for r in open(sys.argv[1]).read().split("\n") if not r.startswith("#")]
with open(sys.argv[2], "w") as f:
    f.write(rows[0] + "\n")
    for r in rows[1:]:
        if r and not r.startswith("#"):
            i, *x = r.split(",")
            f.write(",".join([i] + ["%.9f" % (10 * float(v)) for v in x]) + "\n")
PY
expect 3 "$hoikit" object register --markers "$tmp/far.csv" --mesh "$tmp/blob/object.ply"
err_has "far.csv"
err_has "within alpha"

# An open mesh (a tetrahedron without its base).
cat >"$tmp/open.ply" <<'PLY'
ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 3
property list uchar int vertex_indices
end_header
0 0 0
0.05 0 0
0 0.05 0
0 0 0.05
3 0 1 3
3 1 2 3
3 2 0 3
PLY
expect 3 "$hoikit" object register --markers "$tmp/blob/markers.csv" --mesh "$tmp/open.ply"
err_has "open.ply"
err_has "not closed"

# Usage: a missing option, a negative alpha.
expect 2 "$hoikit" object register --mesh "$tmp/blob/object.ply"
expect 2 "$hoikit" object register --markers "$tmp/blob/markers.csv" \
  --mesh "$tmp/blob/object.ply" --alpha -1
echo "cli object register: ok"
