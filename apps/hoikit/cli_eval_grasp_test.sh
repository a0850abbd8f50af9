#!/bin/sh
# hoikit eval grasp against an independent numpy computation (seed 003 §F): Pen.V of two
# overlapping cubes (1 mm lattice centres inside both boxes, = the closed form 500 mm^3)
# and of two overlapping spheres (the lens volume pi (4R + d)(2R - d)^2 / 12 and the
# lattice count inside both analytic spheres, within the meshes' and voxels'
# discretisation), Con.R and Col.R of constructed scenes exactly, the same scenes placed
# by a poses file; an open mesh and a missing pose are bad input naming the file.
# Usage: cli_eval_grasp_test.sh HOIKIT TMPDIR
hoikit=$1
tmp=$2
. "$(dirname "$0")/cli_test_lib.sh"
rm -rf "$tmp" && mkdir -p "$tmp" || fail "cannot make $tmp"

/usr/bin/python3 - "$tmp" <<'PY' || fail "python"
import json, sys
import numpy as np
tmp = sys.argv[1]

def write_ply(path, v, f):
    c = v.mean(axis=0)
    faces = []
    for t in f:  # convex meshes: orient every triangle away from the centroid
        a, b, d = v[t[0]], v[t[1]], v[t[2]]
        faces.append(t if np.cross(b - a, d - a) @ ((a + b + d) / 3 - c) > 0 else t[::-1])
    with open(path, "w") as out:
        out.write("ply\nformat ascii 1.0\nelement vertex %d\n" % len(v))
        out.write("property double x\nproperty double y\nproperty double z\n")
        out.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(faces))
        for p in v:
            out.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in faces:
            out.write("3 %d %d %d\n" % tuple(t))

def box(lo, hi):
    v = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    quads = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return v, [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]

def sphere(r, centre, rings=48, segments=72):
    v = [[0, 0, r]]
    for i in range(1, rings):
        th = np.pi * i / rings
        for j in range(segments):
            ph = 2 * np.pi * j / segments
            v.append([r * np.sin(th) * np.cos(ph), r * np.sin(th) * np.sin(ph), r * np.cos(th)])
    v.append([0, 0, -r])
    f = []
    ring = lambda i, j: 1 + (i - 1) * segments + j % segments
    for j in range(segments):
        f.append((0, ring(1, j), ring(1, j + 1)))
        f.append((len(v) - 1, ring(rings - 1, j + 1), ring(rings - 1, j)))
    for i in range(1, rings - 1):
        for j in range(segments):
            f.append((ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)))
            f.append((ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)))
    return np.array(v) + centre, f

mm = 1e-3
# Cubes: hand [0.5, 10.5]^3 mm, tool the same shifted 5 mm in x.
write_ply(f"{tmp}/hand_cube.ply", *box(np.full(3, 0.5 * mm), np.full(3, 10.5 * mm)))
write_ply(f"{tmp}/tool_cube.ply", *box(np.array([5.5, 0.5, 0.5]) * mm, np.array([15.5, 10.5, 10.5]) * mm))
g = np.arange(-5, 40)
X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
inside_hand = (X > 0.5) & (X < 10.5) & (Y > 0.5) & (Y < 10.5) & (Z > 0.5) & (Z < 10.5)
inside_tool = (X > 5.5) & (X < 15.5) & (Y > 0.5) & (Y < 10.5) & (Z > 0.5) & (Z < 10.5)
cubes = float(np.sum(inside_hand & inside_tool)) * mm ** 3
# Spheres: R = 10 mm, centres 10 mm apart, off the lattice.
R, d = 10 * mm, 10 * mm
c1, c2 = np.array([0.0, 0.0, 0.0]), np.array([d, 0.3 * mm, 0.7 * mm])
write_ply(f"{tmp}/hand_sphere.ply", *sphere(R, c1))
write_ply(f"{tmp}/tool_sphere.ply", *sphere(R, c2))
g = np.arange(-15, 26) * mm
P = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
both = (np.linalg.norm(P - c1, axis=1) < R) & (np.linalg.norm(P - c2, axis=1) < R)
lens = np.pi * (4 * R + d) * (2 * R - d) ** 2 / 12
# Scene for the ratios: tool = the tool cube, target = a cube at x = 30..40 mm; hands:
# the hand cube (contact, Pen.V), one far away, one overlapping the target only.
write_ply(f"{tmp}/target.ply", *box(np.array([30.5, 0.5, 0.5]) * mm, np.array([40.5, 10.5, 10.5]) * mm))
write_ply(f"{tmp}/hand_far.ply", *box(np.full(3, 200.5 * mm), np.full(3, 210.5 * mm)))
write_ply(f"{tmp}/hand_target.ply", *box(np.array([35.5, 0.5, 0.5]) * mm, np.array([45.5, 10.5, 10.5]) * mm))
v, f = box(np.zeros(3), np.full(3, 0.01))
write_ply(f"{tmp}/open.ply", v, f[:-1])
# The same three hands as one mesh placed by poses (frames 0, 1, 2), the tool at the identity.
with open(f"{tmp}/poses.csv", "w") as out:
    out.write("frame,mesh,tx,ty,tz,qw,qx,qy,qz\n")
    for frame, t in enumerate(([0, 0, 0], [0.2, 0.2, 0.2], [0.035, 0, 0])):
        out.write("%d,r,%r,%r,%r,1,0,0,0\n" % (frame, *t))
        out.write("%d,t,0,0,0,1,0,0,0\n%d,o,0,0,0,1,0,0,0\n" % (frame, frame))
with open(f"{tmp}/no_tool.csv", "w") as out:
    out.write("frame,mesh,tx,ty,tz,qw,qx,qy,qz\n0,r,0,0,0,1,0,0,0\n")
json.dump({"cubes": cubes, "spheres_lattice": float(both.sum()) * mm ** 3, "lens": lens},
          open(f"{tmp}/expected.json", "w"))
PY

expect 0 "$hoikit" eval grasp --hand "$tmp/hand_cube.ply" --object "$tmp/tool_cube.ply" --json
cp "$tmp/out" "$tmp/cubes.json"
expect 0 "$hoikit" eval grasp --hand "$tmp/hand_sphere.ply" --object "$tmp/tool_sphere.ply" --json
cp "$tmp/out" "$tmp/spheres.json"
expect 0 "$hoikit" eval grasp --hand "$tmp/hand_cube.ply" "$tmp/hand_far.ply" \
  "$tmp/hand_target.ply" --object "$tmp/tool_cube.ply" --target "$tmp/target.ply" --json
cp "$tmp/out" "$tmp/scene.json"
expect 0 "$hoikit" eval grasp --hand "$tmp/hand_cube.ply" --object "$tmp/tool_cube.ply" \
  --target "$tmp/target.ply" --poses "$tmp/poses.csv" --json
cp "$tmp/out" "$tmp/posed.json"
/usr/bin/python3 - "$tmp" <<'PY' || fail "grasp metrics differ"
import json, sys
tmp = sys.argv[1]
want = json.load(open(f"{tmp}/expected.json"))
cubes = json.load(open(f"{tmp}/cubes.json"))
assert abs(cubes["Pen_V_m3"] - want["cubes"]) <= 1e-18, (cubes["Pen_V_m3"], want["cubes"])
assert abs(want["cubes"] - 500e-9) <= 1e-18
assert cubes["Con_R"] == 1.0 and cubes["Col_R"] == 0.0 and cubes["pitch_m"] == 0.001
spheres = json.load(open(f"{tmp}/spheres.json"))
v = spheres["Pen_V_m3"]
assert abs(v - want["lens"]) <= 0.03 * want["lens"], (v, want["lens"])
assert abs(v - want["spheres_lattice"]) <= 0.03 * want["spheres_lattice"], (v, want["spheres_lattice"])
for name in ("scene", "posed"):
    s = json.load(open(f"{tmp}/{name}.json"))
    assert s["samples"] == 3, s
    assert [p["contact"] for p in s["per_sample"]] == [True, False, False], s
    assert [p["collision"] for p in s["per_sample"]] == [False, False, True], s
    assert abs(s["Con_R"] - 1 / 3) < 1e-15 and abs(s["Col_R"] - 1 / 3) < 1e-15, s
    assert abs(s["Pen_V_m3"] - want["cubes"] / 3) <= 1e-18, s
PY
expect 0 "$hoikit" eval grasp --hand "$tmp/hand_cube.ply" --object "$tmp/tool_cube.ply"
grep -q "^Con.R 1.0000" "$tmp/out" || fail "no summary line: $(cat "$tmp/out")"

expect 3 "$hoikit" eval grasp --hand "$tmp/open.ply" --object "$tmp/tool_cube.ply"
err_has "open.ply"
err_has "not closed"
expect 3 "$hoikit" eval grasp --hand "$tmp/hand_cube.ply" --object "$tmp/tool_cube.ply" \
  --poses "$tmp/no_tool.csv"
err_has "no_tool.csv"
err_has "no pose of mesh 't'"
expect 2 "$hoikit" eval grasp --hand "$tmp/hand_cube.ply" --object "$tmp/tool_cube.ply" --pitch 0
echo "cli eval grasp: ok"
