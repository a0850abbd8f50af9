#!/bin/sh
# CLI test of `hoikit hands triangulate --smooth` on a short synthetic box session: the
# JSON summary has the smoothing's counts and, against the ground truth, a smoothed
# MPJPE below the per-frame oracle's; the file has no NaN; aniposelib's formulation
# runs; bad weights are usage errors naming the option.
# Usage: cli_hands_smooth_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

"$hoikit" simulate hands-multiview --out "$tmp/s" --rig box --frames 60 >/dev/null ||
  fail "simulate hands-multiview"
expect 0 "$hoikit" hands triangulate "$tmp/s" --smooth --json
cp "$tmp/out" "$tmp/smooth.json"
for key in '"smooth"' '"filled_points"' '"missing_points"' '"skipped_frames"' \
  '"frames_per_s"' '"edge_length_mm"' '"acceleration_sigma_m_s2"'; do
  grep -q "$key" "$tmp/smooth.json" || fail "no $key in the summary"
done
# The first "oracle_mpjpe_mm" is the per-frame one; the smoothed "mpjpe_mm" is the one
# after "formulation".
oracle=$(grep -m 1 '"oracle_mpjpe_mm"' "$tmp/smooth.json" | sed 's/.*: *\([0-9.e+-]*\).*/\1/')
smooth=$(sed -n '/"smooth"/,$p' "$tmp/smooth.json" | grep -m 1 '"mpjpe_mm"' |
  sed 's/.*: *\([0-9.e+-]*\).*/\1/')
awk -v s="$smooth" -v o="$oracle" 'BEGIN { exit !(s > 0 && s < o) }' ||
  fail "smoothed MPJPE $smooth mm is not below the oracle's $oracle mm"
grep -qi 'nan' "$tmp/s/hands/keypoints3d.jsonl" && fail "NaN in keypoints3d.jsonl"

expect 0 "$hoikit" hands triangulate "$tmp/s" --smooth --smooth-formulation anipose \
  --out "$tmp/anipose.jsonl" --json
grep -q '"formulation": "anipose"' "$tmp/out" || fail "anipose formulation not reported"

expect 2 "$hoikit" hands triangulate "$tmp/s" --smooth --accel-sigma 0
grep -q -- '--accel-sigma' "$tmp/err" || fail "--accel-sigma 0 not named"
expect 2 "$hoikit" hands triangulate "$tmp/s" --smooth --smooth-loss l2
grep -q -- '--smooth-loss' "$tmp/err" || fail "--smooth-loss l2 not named"
expect 0 "$hoikit" hands triangulate --help
grep -q 'm/s^2' "$tmp/out" || fail "--help does not state the acceleration unit"
echo "cli hands smooth: ok (smoothed $smooth mm, oracle $oracle mm)"
