#!/bin/sh
# CLI test of `hoikit batch` on this machine: results byte-identical to plain runs, a
# summary table of every session, a second batch skipping them all, a broken session
# reported with its log and redone alone after the fix, a killed batch completing only
# what was missing, and the bad-input errors. Usage: cli_batch_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"
. "$(dirname "$0")/cli_batch_lib.sh"

make_sessions 6
expect 0 "$hoikit" batch --quiet run "$tmp/s1" "$tmp/s2" "$tmp/s3" --jobs 2 \
  --out "$tmp/t.csv" --out "$tmp/t.json"
for s in s1 s2 s3; do same_results "$tmp/$s"; done
[ "$(grep -c ',ok,' "$tmp/t.csv")" -eq 3 ] || fail "the table lacks a session: $(cat "$tmp/t.csv")"
head -1 "$tmp/t.csv" | grep -q "run.track.object.steps_tracked" ||
  fail "the table lacks the track's figures: $(head -1 "$tmp/t.csv")"
grep -q '"ok": 3' "$tmp/t.json" || fail "the JSON table's counts"

# Again: every session is up to date.
# (A list file: relative paths are relative to its folder.)
printf '%s\n' "$tmp/s1" "s2" "# a comment" "" "$tmp/s3" >"$tmp/list.txt"
expect 0 "$hoikit" batch --quiet run "$tmp/list.txt" --out "$tmp/t2.csv"
grep -q "0 ok, 3 skipped (up to date), 0 failed" "$tmp/out" || fail "not skipped: $(cat "$tmp/out")"
[ "$(table_figures "$tmp/t.csv")" = "$(table_figures "$tmp/t2.csv" | sed 's/^skipped/ok/')" ] ||
  fail "the second table's figures differ"

# A broken session fails with its stage's message and log; the others are skipped.
mv "$tmp/s2/session.yaml" "$tmp/s2.yaml"
expect 3 "$hoikit" batch --quiet run "$tmp/s1" "$tmp/s2" "$tmp/s3" "$tmp/nothing"
grep -q "^failed .*s2 .*\[run: exit 3\]" "$tmp/out" || fail "s2 not reported: $(cat "$tmp/out")"
grep -q "session.yaml" "$tmp/out" || fail "no log tail naming the file: $(cat "$tmp/out")"
grep -q "nothing.*not a session folder" "$tmp/out" || fail "a missing folder not reported"
grep -q "0 ok, 2 skipped (up to date), 2 failed" "$tmp/out" || fail "counts: $(cat "$tmp/out")"
mv "$tmp/s2.yaml" "$tmp/s2/session.yaml"
expect 0 "$hoikit" batch --quiet run "$tmp"/s[123]
grep -q "1 ok, 2 skipped" "$tmp/out" || fail "the fixed session not redone alone: $(cat "$tmp/out")"
same_results "$tmp/s2"

# A batch killed after its first session, with its running stage (Ctrl-C reaches the
# whole process group; setsid gives the batch a group of its own here): the restart
# completes only the rest.
setsid "$hoikit" batch --quiet run "$tmp/s4" "$tmp/s5" "$tmp/s6" --jobs 1 >"$tmp/killed.out" 2>&1 &
batch=$!
n=0
until grep -q '"sha256"' "$tmp/s4/.hoikit_batch/manifest.json" 2>/dev/null; do
  n=$((n + 1))
  [ "$n" -lt 600 ] || fail "s4 never finished"
  sleep 0.1
done
kill -INT -- "-$batch" 2>/dev/null
wait "$batch"
expect 0 "$hoikit" batch --quiet run "$tmp/s4" "$tmp/s5" "$tmp/s6" --jobs 2
grep -q "^skipped .*s4 " "$tmp/out" || fail "s4 was run again: $(cat "$tmp/out")"
grep -q " 0 failed" "$tmp/out" || fail "the restart failed: $(cat "$tmp/out")"
for s in s4 s5 s6; do same_results "$tmp/$s"; done

# Bad input.
expect 2 "$hoikit" batch run,trak "$tmp/s1"
err_has 'unknown stage "trak" in "run,trak"; the stages are calibrate, locate'
expect 3 "$hoikit" batch run "$tmp/nope*"
err_has "no session folder matches $tmp/nope*"
expect 4 "$hoikit" batch run "$tmp/s1" --force --slurm --sbatch /nonexistent/sbatch \
  --work "$tmp/w"
err_has "cannot run /nonexistent/sbatch"
rm -rf "$tmp"
echo "cli batch: ok"
