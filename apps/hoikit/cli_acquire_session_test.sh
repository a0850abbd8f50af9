#!/bin/sh
# CLI test of a whole session from `hoikit acquire` against `hoikit device-sim`: auto
# with 6 calibration views first and 2 steps (480x270 virtual cameras), then `hoikit run` and `hoikit
# compare --json`: the object's poses against the box world's truth, and the forces of
# capture/forces.csv against the simulator's true contact forces within the sensor
# noise. The full case (20 steps at --max-velocity 300, 960x540) and its figures are in
# docs/acquisition.md "Measured".
# Usage: cli_acquire_session_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
here=$(dirname "$0")
rm -rf "$tmp"
mkdir -p "$tmp"
. "$here/cli_test_lib.sh"
. "$here/cli_acquire_lib.sh"

cams="--cameras sim --width 480 --height 270 --quiet"
start_sim box 2 200
expect 0 "$hoikit" acquire --port "$tmp/box" $cams --json auto --calib-views 6 --steps 2 \
  --max-velocity 500 --accel 5000 --out "$tmp/s"
[ "$(ls "$tmp/s/calib/left" | wc -l)" -eq 6 ] || fail "auto --calib-views 6 did not write 6 views"
grep -q '"steps_captured": 2' "$tmp/out" || fail "auto did not capture 2 steps"
stop_sim
expect 0 "$hoikit" run --quiet "$tmp/s"
expect 0 "$hoikit" compare --json "$tmp/s"
/usr/bin/python3 - "$tmp/out" "$tmp/s" <<'PY' || fail "the session is not accurate"
import csv, json, sys
o = json.load(open(sys.argv[1]))["object"]
assert o["steps_tracked"] == 2, o
# 480x270 images and 6 views: looser than the 960x540 run's 0.03 deg / 0.05 mm; a step
# rendered at another angle than the manifest's would be off by degrees.
assert o["rot_err_deg_rms"] < 1.0 and o["trans_err_mm_rms"] < 1.0, o
def rows(path):
    return list(csv.DictReader(l for l in open(path) if l[0] != "#"))
forces = rows(sys.argv[2] + "/capture/forces.csv")
truth = rows(sys.argv[2] + "/ground_truth/contact_forces.csv")
assert [r["step"] for r in forces] == ["0", "1"], forces
assert len(truth) == 8, truth
# Sensor noise 0.02 N, 5 readings averaged (0.009 N), 12-bit ADC through the curve.
worst = max(abs(float(forces[int(t["step"])][t["finger"] + "_n"]) - float(t["normal_n"]))
            for t in truth)
assert worst < 0.05, worst
print("object rms %.3f deg %.3f mm, forces within %.3f N" %
      (o["rot_err_deg_rms"], o["trans_err_mm_rms"], worst))
PY
# The learning export carries each sensor's raw counts from capture/forces_raw.csv.
expect 0 "$hoikit" dataset export "$tmp/s" --out "$tmp/d" --quiet
/usr/bin/python3 - "$tmp/d" "$tmp/s" <<'PY' || fail "the export lacks the raw counts"
import csv, json, sys
samples = [json.loads(l) for l in open(sys.argv[1] + "/index.jsonl")]
raw = list(csv.DictReader(l for l in open(sys.argv[2] + "/capture/forces_raw.csv")
                          if l[0] != "#"))
assert len(samples) == 2, len(samples)
for s in samples:
    row = raw[s["step"]]
    assert len(s["forces"]) == 4, s["forces"]
    for finger, f in s["forces"].items():
        assert f["raw"] == float(row[finger + "_raw"]), (s["step"], finger, f)
PY
rm -rf "$tmp"
echo "cli acquire session: ok"
