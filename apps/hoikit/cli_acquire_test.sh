#!/bin/sh
# CLI test of `hoikit acquire` against `hoikit device-sim` with the virtual cameras:
#   - bad input: a port that is not a box, a velocity outside [1, 500], an unwritable
#     session folder, a resume of nothing (exit codes 2 and 4, messages);
#   - calib + auto (4 steps, small images), then `hoikit run` and `hoikit compare
#     --json` on the session: the object's pose error against the truth, and the
#     forces against the simulator's true contact forces;
#   - the same acquisition through garbled and dropped lines and one disconnection:
#     every step once, the faults counted, the same step files;
#   - an acquisition killed (SIGKILL) after two steps and resumed: the same images,
#     session.yaml and truth, the forces within the sensor noise (fresh readings).
# Usage: cli_acquire_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

if ! "$hoikit" device-sim --help >/dev/null 2>&1; then
  echo "cli acquire: skipped (no hoikit device-sim)"
  exit 0
fi

sim=""
start_sim() {  # start_sim NAME [device-sim options]: the box at $tmp/NAME
  link="$tmp/$1"
  shift
  "$hoikit" device-sim --quiet --link "$link" --seed 1 --world-steps 4 --steps-per-rev 400 \
    --start-position 50 "$@" \
    >"$tmp/sim.out" 2>"$tmp/sim.err" &
  sim=$!
  i=0
  while [ ! -e "$link" ]; do
    i=$((i + 1))
    [ "$i" -gt 200 ] && fail "device-sim did not start: $(cat "$tmp/sim.err")"
    sleep 0.05
  done
}
stop_sim() {
  kill "$sim" 2>/dev/null
  wait "$sim" 2>/dev/null
  sim=""
}
trap '[ -n "$sim" ] && kill "$sim" 2>/dev/null' EXIT

cams="--cameras sim --width 640 --height 360 --quiet --timeout-ms 100"

# Bad input.
expect 4 "$hoikit" acquire --port /dev/null $cams status
grep -q "/dev/null: not a serial port" "$tmp/err" || fail "a non-terminal port was not refused"
expect 4 "$hoikit" acquire --port "$tmp/none" $cams status
grep -q "cannot open the serial port" "$tmp/err" || fail "a missing port was not named"
start_sim box
expect 2 "$hoikit" acquire --port "$tmp/box" $cams auto --steps 4 --max-velocity 600 \
  --out "$tmp/x"
grep -q -- "--max-velocity = 600 steps/s is outside \[1, 500\]" "$tmp/err" ||
  fail "a velocity above 500 was not refused"
expect 2 "$hoikit" acquire --port "$tmp/box" $cams auto --steps 4 --max-velocity 0 --out "$tmp/x"
expect 2 "$hoikit" acquire --port "$tmp/box" $cams auto --steps 7 --out "$tmp/x"
grep -q "does not divide" "$tmp/err" || fail "--steps 7 of 400 was accepted"
expect 2 "$hoikit" acquire --port "$tmp/box" $cams auto --steps 4 --resume --out "$tmp/x"
grep -q "nothing to resume" "$tmp/err" || fail "a resume of nothing was accepted"
touch "$tmp/file"
expect 4 "$hoikit" acquire --port "$tmp/box" $cams auto --steps 4 --out "$tmp/file/s"
expect 0 "$hoikit" acquire --port "$tmp/box" $cams status --json
grep -q '"homed"' "$tmp/out" || fail "status --json lacks the gripper"
expect 0 "$hoikit" acquire --port "$tmp/box" $cams forces --rate 20 --seconds 0.5
grep -q "^t_ms,thumb_raw," "$tmp/out" || fail "forces printed no header"
[ "$(wc -l <"$tmp/out")" -ge 6 ] || fail "forces streamed fewer than 5 samples in 0.5 s at 20 Hz"
expect 2 "$hoikit" acquire --port "$tmp/box" $cams light 50 --panel nowhere
grep -q "no panel \`nowhere\`" "$tmp/err" || fail "an unknown panel was accepted"
expect 0 "$hoikit" acquire --port "$tmp/box" $cams light 50 --panel left

# A complete session: calibration views, 4 steps, then run and compare.
expect 0 "$hoikit" acquire --port "$tmp/box" $cams calib --views 8 --out "$tmp/s"
expect 0 "$hoikit" acquire --port "$tmp/box" $cams --json auto --steps 4 \
  --max-velocity 500 --accel 5000 --out "$tmp/s"
cp "$tmp/out" "$tmp/clean.json"
grep -q '"steps_captured": 4' "$tmp/out" || fail "auto did not capture 4 steps"
stop_sim
expect 0 "$hoikit" run --quiet "$tmp/s"
expect 0 "$hoikit" compare --json "$tmp/s"
python3 - "$tmp/out" "$tmp/s" <<'PY' || fail "the session is not accurate: $(cat "$tmp/py")"
import csv, json, sys
c = json.load(open(sys.argv[1]))
o = c["object"]
assert o["steps_tracked"] == 4, o
# 640x360 images, 8 views: looser than the demo's full-size 0.1 deg / 0.5 mm.
assert o["rot_err_deg_rms"] < 0.3 and o["trans_err_mm_rms"] < 1.0, o
forces = list(csv.DictReader(l for l in open(sys.argv[2] + "/capture/forces.csv") if l[0] != "#"))
truth = list(csv.DictReader(l for l in open(sys.argv[2] + "/ground_truth/contact_forces.csv")
                            if l[0] != "#"))
worst = 0
for t in truth:
    measured = float(forces[int(t["step"])][t["finger"] + "_n"])
    worst = max(worst, abs(measured - float(t["normal_n"])))
assert worst < 0.1, worst  # sensor noise 0.02 N, 5 samples, ADC and curve
print("object rms %.3f deg %.3f mm, forces within %.3f N" %
      (o["rot_err_deg_rms"], o["trans_err_mm_rms"], worst))
PY

# Faults: garbled and dropped lines, latency, one disconnection, one stall.
start_sim faulty --garble-rate 0.05 --drop-rate 0.02 --latency-ms 5 --disconnect-after 12 \
  --stall 2
expect 0 "$hoikit" acquire --port "$tmp/faulty" $cams --json auto --steps 4 \
  --max-velocity 500 --accel 5000 --out "$tmp/f"
stop_sim
python3 - "$tmp/out" <<'PY' || fail "the faults were not counted"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["steps_captured"] == 4 and s["complete"], s
assert s["reconnects"] == 1 and s["retries"] > 0, s
assert s["motion"]["stalls"] == 1 and s["motion"]["recoveries"] >= 1, s
PY
[ "$(grep -c '"step"' "$tmp/f/capture/manifest.jsonl")" -eq 4 ] || fail "a step twice"
for k in 000 001 002 003; do
  for c in left right top front; do
    cmp -s "$tmp/s/capture/step_$k/$c.png" "$tmp/f/capture/step_$k/$c.png" ||
      fail "step $k $c differs after faults"
  done
done

# Killed after two steps, resumed: the same files.
start_sim again
"$hoikit" acquire --port "$tmp/again" $cams auto --steps 4 --max-velocity 200 --accel 5000 \
  --out "$tmp/k" >/dev/null 2>&1 &
run=$!
i=0
steps_in() {  # steps_in SESSION: the steps its manifest lists
  n=$(grep -c '"step"' "$1/capture/manifest.jsonl" 2>/dev/null)
  echo "${n:-0}"
}
while [ "$(steps_in "$tmp/k")" -lt 2 ]; do
  i=$((i + 1))
  [ "$i" -gt 600 ] && fail "the acquisition did not reach step 2"
  sleep 0.05
done
kill -9 "$run"
wait "$run" 2>/dev/null
expect 0 "$hoikit" acquire --port "$tmp/again" $cams auto --steps 4 --max-velocity 200 \
  --accel 5000 --resume --json --out "$tmp/k"
grep -q '"steps_resumed": [23]' "$tmp/out" || fail "the resume did not start from the manifest"
stop_sim
for f in session.yaml ground_truth/object_poses.yaml ground_truth/contact_forces.csv \
  capture/step_000/left.png capture/step_001/right.png capture/step_002/top.png \
  capture/step_003/front.png; do
  cmp -s "$tmp/f/$f" "$tmp/k/$f" || fail "$f differs after the resume"
done
# The forces are fresh readings of the simulated sensors (new noise): within noise.
python3 - "$tmp/f" "$tmp/k" <<'PY' || fail "the resumed forces differ beyond the noise"
import csv, sys
def rows(d):
    return list(csv.DictReader(l for l in open(d + "/capture/forces.csv") if l[0] != "#"))
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert [r["step"] for r in a] == [r["step"] for r in b] == ["0", "1", "2", "3"]
assert all(abs(float(x[k]) - float(y[k])) < 0.1 for x, y in zip(a, b) for k in x if k.endswith("_n"))
PY
ls -a "$tmp/k/capture" | grep -q partial && fail "a partial step folder was left"
rm -rf "$tmp"
echo "cli acquire: ok"
