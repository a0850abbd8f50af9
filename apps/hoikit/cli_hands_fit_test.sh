#!/bin/sh
# CLI test of `hoikit hands fit` on a short synthetic box session whose hands are the
# stand-in mesh model: the JSON summary has the issue's keys, the fitted keypoints beat
# the triangulated ones against the truth, the mesh error is a few millimetres, the
# file has no NaN; `hoikit eval hand --format hand-fit` measures the written file
# against the session's truth with the fit's own figures, and a value of the wrong type
# in it is bad input naming the file, line and key; bad options are usage errors, a
# missing model file is bad input.
# Usage: cli_hands_fit_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

"$hoikit" simulate hands-multiview --out "$tmp/s" --rig box --frames 16 >/dev/null ||
  fail "simulate hands-multiview"
test -s "$tmp/s/ground_truth/hand_meshes.jsonl" || fail "no mesh truth written"
expect 0 "$hoikit" hands fit "$tmp/s" --json
cp "$tmp/out" "$tmp/fit.json"
for key in '"mpjpe_mm"' '"mpvpe_mm"' '"pa_mpvpe_mm"' '"oracle_mpjpe_mm"' \
  '"triangulated_mpjpe_mm"' '"penetration_mm3"' '"contact_fraction"' '"frames_per_s"'; do
  grep -q "$key" "$tmp/fit.json" || fail "no $key in the summary"
done
value() { grep -m 1 "\"$1\"" "$tmp/fit.json" | sed 's/.*: *\([0-9.e+-]*\).*/\1/'; }
fit=$(value mpjpe_mm)
tri=$(value triangulated_mpjpe_mm)
mpvpe=$(value mpvpe_mm)
awk -v f="$fit" -v t="$tri" 'BEGIN { exit !(f > 0 && f < t) }' ||
  fail "fitted MPJPE $fit mm is not below the triangulated $tri mm"
awk -v m="$mpvpe" 'BEGIN { exit !(m > 0 && m < 3) }' || fail "MPVPE $mpvpe mm"
test -s "$tmp/s/hands/hand_fit.jsonl" || fail "no hand_fit.jsonl"
grep -qi 'nan' "$tmp/s/hands/hand_fit.jsonl" && fail "NaN in hand_fit.jsonl"

# hoikit eval hand on the written file: the same MPJPE and MPVPE as hands fit measured.
expect 0 "$hoikit" eval hand --format hand-fit --pred "$tmp/s/hands/hand_fit.jsonl" \
  --gt "$tmp/s" --json
cp "$tmp/out" "$tmp/eval.json"
eval_value() { grep -m 1 "\"$1\"" "$tmp/eval.json" | sed 's/.*: *\([0-9.e+-]*\).*/\1/'; }
eval_mpjpe=$(eval_value mpjpe_mm)
eval_mpvpe=$(eval_value mpvpe_mm)
awk -v a="$eval_mpjpe" -v b="$fit" 'BEGIN { d = a - b; exit !(a > 0 && d * d < 1e-12) }' ||
  fail "eval hand MPJPE $eval_mpjpe mm is not hands fit's $fit mm"
awk -v a="$eval_mpvpe" -v b="$mpvpe" 'BEGIN { d = a - b; exit !(a > 0 && d * d < 1e-12) }' ||
  fail "eval hand MPVPE $eval_mpvpe mm is not hands fit's $mpvpe mm"
expect 2 "$hoikit" eval hand --format hand-fit --pred "$tmp/s/hands/hand_fit.jsonl"
err_has "--gt"
sed '2s/"shape":\[/"shape":["x",/' "$tmp/s/hands/hand_fit.jsonl" >"$tmp/bad_fit.jsonl"
expect 3 "$hoikit" eval hand --format hand-fit --pred "$tmp/bad_fit.jsonl" --gt "$tmp/s"
err_has "bad_fit.jsonl:2:"
err_has "].shape[0]"

expect 2 "$hoikit" hands fit "$tmp/s" --no-joint
grep -q -- '--fixed-shape' "$tmp/err" || fail "--no-joint without --fixed-shape not explained"
expect 2 "$hoikit" hands fit "$tmp/s" --pca 46
grep -q -- '--pca' "$tmp/err" || fail "--pca 46 not named"
expect 3 "$hoikit" hands fit "$tmp/s" --right-model "$tmp/missing.hkm"
grep -q 'missing.hkm' "$tmp/err" || fail "the missing model is not named"
expect 0 "$hoikit" hands fit --help
grep -q 'pixels' "$tmp/out" || fail "--help does not state the units"
echo "cli hands fit: ok"
