#!/bin/sh
# CLI test of `hoikit acquire`'s bad input and device actions, against `hoikit
# device-sim` (the firmware core) and a pseudo-terminal that is not a box:
#   - a port that echoes (the wrong handshake): exit 4 naming it;
#   - a velocity outside [1, 500]: exit 2; an output folder below a file: exit 4;
#     nothing moved;
#   - status --json, forces streamed at a rate, light on no panel (a
#     panel's light: cli_acquire_menu_test.cc);
#   - Ctrl-C (SIGINT) during auto: exit 4 after the step in progress, then --resume.
# The sessions (accuracy, faults, kill and resume) are cli_acquire_session_test.sh and
# cli_acquire_faults_test.sh.
# Usage: cli_acquire_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
here=$(dirname "$0")
rm -rf "$tmp"
mkdir -p "$tmp"
. "$here/cli_test_lib.sh"
. "$here/cli_acquire_lib.sh"

cams="--cameras sim --width 320 --height 180 --quiet --timeout-ms 100"

# A port that is not a box (its other refusals, a regular file, a missing path, a
# silent port, another protocol version: device_client_test.cc).
start_port echo echo
expect 4 "$hoikit" acquire --port "$tmp/echo" $cams --retries 1 status
grep -q "not a hoikit device" "$tmp/err" || fail "an echoing port was taken for a box"
grep -q "$tmp/echo" "$tmp/err" || fail "the refused port was not named"
stop_ports

# Bad options against the box (the others: acquire_auto_stage_test.cc); nothing moves.
start_sim box 4 200
expect 2 "$hoikit" acquire --port "$tmp/box" $cams auto --steps 4 --max-velocity 600 \
  --out "$tmp/x"
grep -q -- "--max-velocity = 600 steps/s is outside \[1, 500\]" "$tmp/err" ||
  fail "a velocity above 500 was not refused"
touch "$tmp/file"
expect 4 "$hoikit" acquire --port "$tmp/box" $cams auto --steps 4 --out "$tmp/file/s"
grep -q "$tmp/file" "$tmp/err" || fail "the unwritable folder was not named"

# The device actions.
expect 0 "$hoikit" acquire --port "$tmp/box" $cams status --json
/usr/bin/python3 - "$tmp/out" <<'PY' || fail "status --json: $(cat "$tmp/out")"
import json, sys
s = json.load(open(sys.argv[1]))
# Nothing moved above: the gripper is not homed and has made no step since power-on.
assert s["homed"] is False and s["position"] == 0 and not s["moving"], s
assert s["serial"] == "SIM-00000001" and s["steps_per_rev"] == 200, s
PY
expect 0 "$hoikit" acquire --port "$tmp/box" $cams forces --rate 20 --seconds 0.5
grep -q "^t_ms,thumb_raw," "$tmp/out" || fail "forces printed no header"
# How many of the 10 samples arrive in 0.5 s depends on the machine's load: at least 2,
# in the box's time order.
/usr/bin/python3 - "$tmp/out" <<'PY' || fail "forces: $(cat "$tmp/out")"
import csv, sys
t = [int(r["t_ms"]) for r in csv.DictReader(open(sys.argv[1]))]
assert len(t) >= 2 and t == sorted(t), t
PY
expect 2 "$hoikit" acquire --port "$tmp/box" $cams light 50 --panel nowhere
grep -q "no panel \`nowhere\`" "$tmp/err" || fail "an unknown panel was accepted"

# Ctrl-C during an automatic acquisition: it stops after the step in progress, says how
# to continue (exit 4), and --resume completes the session.
"$hoikit" acquire --port "$tmp/box" $cams auto --steps 4 --max-velocity 100 --accel 5000 \
  --out "$tmp/c" >"$tmp/c.out" 2>"$tmp/c.err" &
run=$!
i=0
while ! grep -q '"step"' "$tmp/c/capture/manifest.jsonl" 2>/dev/null; do
  i=$((i + 1))
  [ "$i" -gt 400 ] && fail "the acquisition did not reach step 1"
  sleep 0.05
done
kill -INT "$run"
wait "$run"
rc=$?
[ "$rc" -eq 4 ] || fail "Ctrl-C: exit $rc, not 4: $(cat "$tmp/c.err")"
grep -q "interrupted with [1-3] of 4 steps" "$tmp/c.err" || fail "Ctrl-C: $(cat "$tmp/c.err")"
expect 0 "$hoikit" acquire --port "$tmp/box" $cams --json auto --steps 4 --max-velocity 500 \
  --accel 5000 --resume --out "$tmp/c"
grep -q '"complete": true' "$tmp/out" || fail "the interrupted acquisition was not completed"
stop_sim
rm -rf "$tmp"
echo "cli acquire: ok"
