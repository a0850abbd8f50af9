#!/bin/sh
# hoikit eval motion against an independent numpy computation of seed 003 Eq. 12 (J_e,
# T_e, R_e) on random horizons, to 1e-12; a missing prediction and different joint
# counts are bad input naming the file.
# Usage: cli_eval_motion_test.sh HOIKIT TMPDIR
hoikit=$1
tmp=$2
. "$(dirname "$0")/cli_test_lib.sh"
rm -rf "$tmp" && mkdir -p "$tmp" || fail "cannot make $tmp"

# Two horizons of 5 and 3 frames, 21 joints; predictions = truth + noise, rotations
# turned by random small angles. numpy's Eq. 12 into expected.json.
/usr/bin/python3 - "$tmp" <<'PY' || fail "python"
import json, sys
import numpy as np
tmp = sys.argv[1]
rng = np.random.default_rng(7)
def rotation(axis, angle):
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
header = ["horizon", "frame"] + [f"j{i}_{a}" for i in range(21) for a in "xyz"] + \
    ["tx", "ty", "tz"] + [f"r{a}{b}" for a in range(3) for b in range(3)]
rows = {"pred": [], "gt": []}
expected = {}
for name, m in (("h_a", 5), ("h_b", 3)):
    je, te, re = [], [], []
    for k in range(m):
        jt = rng.normal(0, 0.1, (21, 3)); jp = jt + rng.normal(0, 0.01, (21, 3))
        tt = rng.normal(0, 0.2, 3); tp = tt + rng.normal(0, 0.02, 3)
        rt = rotation(rng.normal(size=3), rng.uniform(0, 3))
        rp = rotation(rng.normal(size=3), rng.uniform(0, 0.3)) @ rt
        je.append(np.linalg.norm(jp - jt, axis=1).mean())
        te.append(np.linalg.norm(tp - tt))
        re.append(np.arccos(np.clip((np.trace(rp.T @ rt) - 1) / 2, -1, 1)))
        for key, j, t, r in (("pred", jp, tp, rp), ("gt", jt, tt, rt)):
            rows[key].append([name, str(k)] + ["%.17g" % v for v in
                             list(j.ravel()) + list(t) + list(r.ravel())])
    expected[name] = (np.mean(je), np.mean(te), np.mean(re))
for key in rows:
    with open(f"{tmp}/{key}.csv", "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows[key]:
            f.write(",".join(r) + "\n")
json.dump(expected, open(f"{tmp}/expected.json", "w"))
PY
expect 0 "$hoikit" eval motion --pred "$tmp/pred.csv" --gt "$tmp/gt.csv" --json
/usr/bin/python3 - "$tmp/out" "$tmp/expected.json" <<'PY' || fail "Eq. 12 differs: $(cat "$tmp/out")"
import json, sys
got = json.load(open(sys.argv[1])); want = json.load(open(sys.argv[2]))
assert got["joints"] == 21
for h in got["horizons"]:
    e = want[h["horizon"]]
    for k, v in zip(("J_e_m", "T_e_m", "R_e_rad"), e):
        assert abs(h[k] - v) <= 1e-12, (h["horizon"], k, h[k], v)
for i, k in enumerate(("J_e_m", "T_e_m", "R_e_rad")):
    mean = sum(e[i] for e in want.values()) / len(want)
    assert abs(got["mean"][k] - mean) <= 1e-12, (k, got["mean"][k], mean)
PY
expect 0 "$hoikit" eval motion --pred "$tmp/pred.csv" --gt "$tmp/gt.csv"
grep -q "^mean " "$tmp/out" || fail "no mean row: $(cat "$tmp/out")"

# A true frame without its prediction; fewer joints in the prediction.
head -n 5 "$tmp/pred.csv" >"$tmp/short.csv"
expect 3 "$hoikit" eval motion --pred "$tmp/short.csv" --gt "$tmp/gt.csv"
err_has "gt.csv"
err_has "has no prediction"
/usr/bin/python3 - "$tmp/pred.csv" "$tmp/twenty.csv" <<'PY' || fail "python"
import sys
lines = open(sys.argv[1]).read().split("\n")
cols = lines[0].split(",")
keep = [i for i, c in enumerate(cols) if not c.startswith("j20_")]
with open(sys.argv[2], "w") as f:
    for l in lines:
        if l:
            f.write(",".join(l.split(",")[i] for i in keep) + "\n")
PY
expect 3 "$hoikit" eval motion --pred "$tmp/twenty.csv" --gt "$tmp/gt.csv"
err_has "20 joints per frame"
echo "cli eval motion: ok"
