#!/bin/sh
# CLI test of `hoikit physics`, the command that reads capture/forces.csv: on a 20-step
# box session (true poses and contacts, --truth, to stay fast) the readings balance the
# configuration's mass at every step and give the mass and the CoM along the finger
# line within 5 g / 3 mm of the truth, the height reported not identifiable; a
# reading changed in forces.csv is flagged at its step; a malformed forces.csv is
# refused with exit 3 naming the file, line and column; readings over 2 degrees of
# rotation leave the CoM height not identifiable.
# Usage: cli_physics_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" physics --help
grep -q -- "--truth" "$tmp/out" || fail "--help lacks --truth"
expect 0 "$hoikit" simulate --quiet box --out "$tmp/s" --width 160 --height 90 \
  --calib-views 1
expect 0 "$hoikit" physics "$tmp/s" --truth --json
/usr/bin/python3 - "$tmp/out" <<'PY' || fail "physics on the readings: $(head -c 600 "$tmp/out")"
import json, sys
j = json.load(open(sys.argv[1]))
e = j["equilibrium"]
assert len(j["used_steps"]) == 20, j["used_steps"]
assert e["inconsistent"] == 0, e["inconsistent"]
c = {x["name"]: x for x in j["estimate"]["components"]}
assert c["mass_kg"]["identifiable"] and abs(c["mass_kg"]["error"]) < 0.005, c["mass_kg"]
along = [x for n, x in c.items() if "along" in n][0]
assert along["identifiable"] and abs(along["error"]) < 0.003, along
height = [x for n, x in c.items() if "height" in n][0]
assert not height["identifiable"] and height["value"] is None, height
PY

# The command uses the file: a reading off by 3 N at step 5 is flagged there.
cp -r "$tmp/s" "$tmp/misread"
awk -F, 'BEGIN { OFS = "," } $1 == "5" { $4 = $4 + 3 } { print }' "$tmp/s/capture/forces.csv" \
  >"$tmp/misread/capture/forces.csv"
expect 0 "$hoikit" physics "$tmp/misread" --truth
grep -Eq "^ +5 .*misread" "$tmp/out" || fail "step 5 not flagged: $(cat "$tmp/out")"
grep -Eq "^ +4 .* ok$" "$tmp/out" || fail "step 4 flagged: $(cat "$tmp/out")"

# A malformed forces.csv: exit 3, the file, line and column named.
sed '4s/^\([0-9]*\),\([^,]*\),[^,]*,/\1,\2,abc,/' "$tmp/s/capture/forces.csv" \
  >"$tmp/misread/capture/forces.csv"
expect 3 "$hoikit" physics "$tmp/misread" --truth
grep -q "forces.csv:4" "$tmp/err" || fail "no file:line: $(cat "$tmp/err")"
grep -q "thumb_n" "$tmp/err" || fail "no column: $(cat "$tmp/err")"

# Too little rotation: 3 steps 1 degree apart (the other rows of forces.csv dropped)
# leave the height not identifiable instead of giving a number.
expect 0 "$hoikit" simulate --quiet box --out "$tmp/still" --width 64 --height 64 \
  --steps 360 --calib-views 1
head -n 6 "$tmp/still/capture/forces.csv" >"$tmp/f3" && mv "$tmp/f3" "$tmp/still/capture/forces.csv"
expect 0 "$hoikit" physics "$tmp/still" --truth --json
/usr/bin/python3 - "$tmp/out" <<'PY' || fail "still: $(head -c 600 "$tmp/out")"
import json, sys
j = json.load(open(sys.argv[1]))
h = [x for x in j["estimate"]["components"] if "height" in x["name"]][0]
assert not h["identifiable"] and h["value"] is None, h
PY
rm -rf "$tmp"
echo "cli physics: ok"
