#!/bin/sh
# hoikit eval actions on a constructed case: 6 samples, 6 classes, the true class at a
# known rank in each, so every Top-k is exact; bad labels and scores are bad input
# naming file and line.
# Usage: cli_eval_actions_test.sh HOIKIT TMPDIR
hoikit=$1
tmp=$2
. "$(dirname "$0")/cli_test_lib.sh"
rm -rf "$tmp" && mkdir -p "$tmp" || fail "cannot make $tmp"

cat >"$tmp/scores.csv" <<'CSV'
sample,cut,stir,pour,wipe,scoop,brush
s1,9,1,2,3,4,5
s2,1,9,2,3,4,5
s3,1,2,9,8,4,5
s4,6,5,1,9,8,7
s5,1,2,3,4,5,6
s6,5,5,1,9,8,7
CSV
cat >"$tmp/labels.csv" <<'CSV'
sample,label
s1,cut
s2,stir
s3,wipe
s4,pour
s5,cut
s6,cut
CSV
# Ranks of the true class: s1 1, s2 1, s3 2 (pour 9 above wipe 8), s4 6, s5 6, s6 4
# tied with stir (three scores strictly higher; a tie counts for the label). So Top-1
# is 2/6, Top-2 and Top-3 3/6, Top-4 and Top-5 4/6.
expect 0 "$hoikit" eval actions --scores "$tmp/scores.csv" --labels "$tmp/labels.csv" --json
/usr/bin/python3 - "$tmp/out" <<'PY' || fail "accuracies: $(cat "$tmp/out")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["samples"] == 6 and j["classes"] == 6, j
assert abs(j["top"]["1"]["accuracy"] - 2 / 6) < 1e-15, j
assert abs(j["top"]["5"]["accuracy"] - 4 / 6) < 1e-15, j
PY
expect 0 "$hoikit" eval actions --scores "$tmp/scores.csv" --labels "$tmp/labels.csv" --top 1,2,3
grep -q "Top-2 accuracy 0.5000 (3 of 6)" "$tmp/out" || fail "Top-2: $(cat "$tmp/out")"
grep -q "Top-3 accuracy 0.5000 (3 of 6)" "$tmp/out" || fail "Top-3: $(cat "$tmp/out")"
expect 0 "$hoikit" eval actions --scores "$tmp/scores.csv" --labels "$tmp/labels.csv" --top 4
grep -q "Top-4 accuracy 0.6667 (4 of 6)" "$tmp/out" || fail "Top-4 (tie): $(cat "$tmp/out")"

# A label that is not a class, a sample without scores, a score that is not a number.
printf 'sample,label\ns1,knead\n' >"$tmp/bad_label.csv"
expect 3 "$hoikit" eval actions --scores "$tmp/scores.csv" --labels "$tmp/bad_label.csv"
err_has "bad_label.csv:2"
err_has "knead"
printf 'sample,label\ns9,cut\n' >"$tmp/unknown.csv"
expect 3 "$hoikit" eval actions --scores "$tmp/scores.csv" --labels "$tmp/unknown.csv"
err_has "s9"
sed 's/^s2,1,9/s2,x,9/' "$tmp/scores.csv" >"$tmp/bad_scores.csv"
expect 3 "$hoikit" eval actions --scores "$tmp/bad_scores.csv" --labels "$tmp/labels.csv"
err_has "bad_scores.csv:3"
expect 2 "$hoikit" eval actions --scores "$tmp/scores.csv" --labels "$tmp/labels.csv" --top 0
echo "cli eval actions: ok"
