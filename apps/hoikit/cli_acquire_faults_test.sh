#!/bin/sh
# CLI test of what `hoikit acquire auto` does with faults, against `hoikit device-sim`
# (4 steps, 320x180 virtual cameras):
#   - garbled and dropped replies, latency, one disconnection and one stall: every step
#     captured once, the faults counted in the summary, and no motion executed twice
#     (device-sim's count of ROT and HOME motions started is at most the host's
#     requests), the triggers at the steps' positions;
#   - a run killed (SIGKILL) after two steps and resumed: the same images,
#     session.yaml and truth as the faulty run, the forces within the sensor noise
#     (fresh readings), no partial step folder and no half-written file left.
# Usage: cli_acquire_faults_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
here=$(dirname "$0")
rm -rf "$tmp"
mkdir -p "$tmp"
. "$here/cli_test_lib.sh"
. "$here/cli_acquire_lib.sh"

cams="--cameras sim --width 320 --height 180 --quiet --timeout-ms 100"
start_sim faulty 4 200 --garble-rate 0.05 --drop-rate 0.02 --latency-ms 5 \
  --disconnect-after 12 --stall 2
faulty_sim=$sim
start_sim clean 4 200
clean_sim=${sim#"$faulty_sim"}

# Faults.
expect 0 "$hoikit" acquire --port "$tmp/faulty" $cams --json auto --steps 4 \
  --max-velocity 500 --accel 5000 --out "$tmp/f"
cp "$tmp/out" "$tmp/f.json"
kill $faulty_sim
wait $faulty_sim
sim=$clean_sim
/usr/bin/python3 - "$tmp/f.json" "$tmp/faulty.sim" <<'PY' || fail "the faults: see above"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["steps_captured"] == 4 and s["complete"], s
assert s["reconnects"] == 1 and s["retries"] > 0, s
assert s["motion"]["stalls"] == 1 and s["motion"]["recoveries"] >= 1, s
text = open(sys.argv[2]).read()
device = json.loads(text[text.index("{"):])  # after the terminals' paths
# Retried requests are answered again, not executed again: the box started at most the
# motions the host sent (the stalled one and its recovery included), and only the
# request the disconnection cut off may have been lost.
for box, host in (("rotations", "motions"), ("homings", "homings")):
    sent = s["motion"][host]
    assert sent - s["reconnects"] <= device[box] <= sent, (box, device, s["motion"])
assert device["replays"] > 0 and device["disconnects"] == 1, device
# The triggers at the steps' positions (50 motor steps of 200 apart), in order; a
# TRIG whose reply the disconnection cut off is sent again (a query), so one more.
positions = [t["position_steps"] for t in device["triggers"]]
assert len(positions) <= 4 + s["reconnects"], device
assert sorted(set(positions)) == [0, 50, 100, 150] and positions == sorted(positions), device
PY
[ "$(grep -c '"step"' "$tmp/f/capture/manifest.jsonl")" -eq 4 ] || fail "a step twice"

# Killed after two steps (slow motions, so that the kill comes mid-run), resumed.
"$hoikit" acquire --port "$tmp/clean" $cams auto --steps 4 --max-velocity 60 --accel 5000 \
  --out "$tmp/k" >/dev/null 2>&1 &
run=$!
steps_in() {  # steps_in SESSION: the steps its manifest lists
  n=$(grep -c '"step"' "$1/capture/manifest.jsonl" 2>/dev/null)
  echo "${n:-0}"
}
i=0
while [ "$(steps_in "$tmp/k")" -lt 2 ]; do
  i=$((i + 1))
  [ "$i" -gt 400 ] && fail "the acquisition did not reach step 2"
  sleep 0.05
done
kill -9 "$run"
wait "$run" 2>/dev/null
[ "$(steps_in "$tmp/k")" -lt 4 ] || fail "the run ended before it was killed"
expect 0 "$hoikit" acquire --port "$tmp/clean" $cams auto --steps 4 --max-velocity 500 \
  --accel 5000 --resume --json --out "$tmp/k"
grep -q '"steps_resumed": [23]' "$tmp/out" || fail "the resume did not start from the manifest"
stop_sim
for f in session.yaml ground_truth/object_poses.yaml ground_truth/contact_forces.csv \
  capture/step_000/left.png capture/step_001/right.png capture/step_002/top.png \
  capture/step_003/front.png; do
  cmp -s "$tmp/f/$f" "$tmp/k/$f" || fail "$f differs after the resume"
done
/usr/bin/python3 - "$tmp/f" "$tmp/k" <<'PY' || fail "the resumed session differs"
import csv, os, sys
def rows(d):
    return list(csv.DictReader(l for l in open(d + "/capture/forces.csv") if l[0] != "#"))
def files(d):
    return sorted(os.path.relpath(os.path.join(r, f), d) for r, _, fs in os.walk(d) for f in fs)
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert [r["step"] for r in a] == [r["step"] for r in b] == ["0", "1", "2", "3"], (a, b)
# Fresh readings of the simulated sensors (noise 0.02 N, 5 averaged): within noise.
assert all(abs(float(x[k]) - float(y[k])) < 0.05 for x, y in zip(a, b) for k in x
           if k.endswith("_n")), (a, b)
# The same files, none partial or half-written.
assert files(sys.argv[1]) == files(sys.argv[2]), (files(sys.argv[1]), files(sys.argv[2]))
assert not [f for f in files(sys.argv[2]) if ".partial" in f or ".tmp" in f]
PY
rm -rf "$tmp"
echo "cli acquire faults: ok"
