#!/bin/sh
# CLI test of hoikit simulate handover and hoikit handover: a one-sequence session at
# 10 fps, the JSON summary's figures, the per-frame lines, and bad input (a malformed
# --zone, a missing session, a depth frame of the wrong size: reported, run goes on).
# Usage: cli_handover_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" simulate handover --out "$tmp/s" --sequences 1 --fps 10 --depth-drop 0 --json
grep -q '"seq000"' "$tmp/out" || fail "simulate: $(cat "$tmp/out")"
[ -f "$tmp/s/handover.json" ] || fail "no handover.json"

# A depth frame of the wrong type: a warning naming it, every frame still processed.
cp "$tmp/s/handover.json" "$tmp/s/depth/seq000/000004.png"
expect 0 "$hoikit" handover "$tmp/s" --json
grep -q "000004.png" "$tmp/err" || fail "bad depth not reported: $(cat "$tmp/err")"
for key in state_accuracy transition_latency_frames gate_recall gate_precision frames_per_s; do
  grep -q "\"$key\"" "$tmp/out" || fail "handover --json lacks $key"
done
lines=$(wc -l <"$tmp/s/handover/seq000.jsonl")
frames=$(grep -o '"frames": [0-9]*' "$tmp/s/handover.json" | head -1 | grep -o '[0-9]*$')
[ "$lines" -gt 50 ] || fail "only $lines frame lines"
[ "$lines" -eq "$frames" ] || fail "$lines frame lines for $frames frames"
grep -q '"decision":"hand_object"' "$tmp/s/handover/seq000.jsonl" || fail "never gated"

expect 0 "$hoikit" handover --help
grep -q -- "--depth-proximity" "$tmp/out" || fail "help lacks --depth-proximity"
grep -q "0.005" "$tmp/out" || fail "help lacks the 0.005 m default"

expect 2 "$hoikit" handover "$tmp/s" --zone 1,2,3
grep -q -- "--zone" "$tmp/err" || fail "zone: $(cat "$tmp/err")"
expect 2 "$hoikit" handover "$tmp/s" --overlap-frames 0
grep -q -- "--overlap-frames: must be" "$tmp/err" || fail "overlap-frames: $(cat "$tmp/err")"
expect 3 "$hoikit" handover "$tmp/nowhere"

echo "cli handover: ok"
