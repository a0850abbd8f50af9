#!/bin/sh
# The full acquisition case of docs/acquisition.md "Measured" (minutes; not a test):
# against `hoikit device-sim`, 20 steps of 18 degrees at --max-velocity 300 with
# 960x540 virtual cameras and 12 calibration views; then the same acquisition through
# garbled and dropped lines and one disconnection, and once more killed (SIGKILL) after
# 7 steps and resumed; `hoikit run` and `hoikit compare --json` on the clean session;
# prints the figures.
# Usage: scripts/acquire_reference_run.sh HOIKIT OUTDIR
set -u
H=$1
T=$2
rm -rf "$T"
mkdir -p "$T"
cams="--cameras sim --width 960 --height 540"
sim() {  # sim NAME [device-sim options]: device-sim with its link at $T/NAME
  name=$1
  shift
  "$H" device-sim --quiet --json --link "$T/$name" --seed 1 --world-steps 20 "$@" \
    >"$T/$name.sim" 2>&1 &
  pid=$!
  while [ ! -e "$T/$name" ]; do sleep 0.1; done
}
steps_in() { n=$(grep -c '"step"' "$1/capture/manifest.jsonl" 2>/dev/null); echo "${n:-0}"; }

sim box
/usr/bin/time -f "calib %e s" "$H" acquire --port "$T/box" $cams --quiet calib --views 12 \
  --out "$T/s"
/usr/bin/time -f "auto %e s" "$H" acquire --port "$T/box" $cams --json auto --steps 20 \
  --max-velocity 300 --out "$T/s" >"$T/clean.json" 2>"$T/clean.err"
kill $pid; wait $pid

sim faulty --garble-rate 0.05 --drop-rate 0.02 --disconnect-after 60
/usr/bin/time -f "faulty auto %e s" "$H" acquire --port "$T/faulty" $cams --json auto \
  --steps 20 --max-velocity 300 --out "$T/f" >"$T/faulty.json" 2>"$T/faulty.err"
kill $pid; wait $pid

sim again --garble-rate 0.05 --drop-rate 0.02
"$H" acquire --port "$T/again" $cams auto --steps 20 --max-velocity 300 --out "$T/k" \
  >/dev/null 2>&1 &
run=$!
while [ "$(steps_in "$T/k")" -lt 7 ]; do sleep 0.1; done
kill -9 $run; wait $run 2>/dev/null
echo "killed with $(steps_in "$T/k") steps in the manifest"
/usr/bin/time -f "resume %e s" "$H" acquire --port "$T/again" $cams --json auto --steps 20 \
  --max-velocity 300 --resume --out "$T/k" >"$T/resumed.json" 2>"$T/resumed.err"
kill $pid; wait $pid

for d in f k; do
  n=0
  for k in $(seq -f %03g 0 19); do
    for c in left right top front; do
      cmp -s "$T/s/capture/step_$k/$c.png" "$T/$d/capture/step_$k/$c.png" || n=$((n + 1))
    done
  done
  echo "$d: $n of 80 images differ from the clean run's"
done
/usr/bin/time -f "run %e s" "$H" run --quiet "$T/s" >"$T/run.out" 2>&1
"$H" compare --json "$T/s" >"$T/compare.json"
/usr/bin/python3 - "$T" <<'PY'
import csv, json, math, sys
T = sys.argv[1]
o = json.load(open(T + "/compare.json"))["object"]
print("object: %d steps, rotation rms %.4f deg, translation rms %.4f mm"
      % (o["steps_tracked"], o["rot_err_deg_rms"], o["trans_err_mm_rms"]))
keys = ("steps_captured", "steps_resumed", "complete", "requests", "retries", "timeouts",
        "garbled", "reconnects")
for name, sim in (("clean", "box"), ("faulty", "faulty"), ("resumed", "again")):
    s = json.load(open("%s/%s.json" % (T, name)))
    t = open("%s/%s.sim" % (T, sim)).read()
    d = json.loads(t[t.index("{"):])
    print(name, {k: s[k] for k in keys}, "host", s["motion"],
          "box", {k: d[k] for k in ("rotations", "homings", "replays", "disconnects")})
def rows(p):
    return list(csv.DictReader(l for l in open(p) if l[0] != "#"))
forces = rows(T + "/s/capture/forces.csv")
truth = rows(T + "/s/ground_truth/contact_forces.csv")
e = [float(forces[int(t["step"])][t["finger"] + "_n"]) - float(t["normal_n"]) for t in truth]
print("forces: %d readings, max |error| %.4f N, rms %.4f N, mean %.4f N"
      % (len(e), max(map(abs, e)), math.sqrt(sum(x * x for x in e) / len(e)), sum(e) / len(e)))
k = rows(T + "/k/capture/forces.csv")
print("resumed forces against the clean run's: max |difference| %.4f N"
      % max(abs(float(a[c]) - float(b[c])) for a, b in zip(forces, k) for c in a if c.endswith("_n")))
PY
