#!/bin/sh
# Runs each libFuzzer target of tests/fuzz for SECONDS from its seed corpus
# (tests/data/fuzz/corpus/<target>, read only; new inputs go to BUILD/corpus/<target>)
# and prints one line per target: executions, coverage (cov), features (ft), corpus
# size, crashes. A crashing input is left in BUILD/artifacts/<target>/: copy it to
# tests/data/fuzz/regressions/<target>/ so that the normal build's replay test keeps it.
# Usage: run_fuzz.sh BUILD SECONDS TARGET...
set -u
build=$1
seconds=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
status=0
for target in "$@"; do
  corpus="$build/corpus/$target"
  artifacts="$build/artifacts/$target/"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz_$target.log"
  "$build/tests/fuzz/hoikit_fuzz_$target" -max_total_time="$seconds" -timeout=1 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$corpus" "$root/tests/data/fuzz/corpus/$target" >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
  ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
  corp=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\).*/\1/p')
  crashes=$(ls "$artifacts" | wc -l)
  echo "fuzz $target: ${runs:-0} executions, cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}, $crashes crash inputs (exit $rc, log $log)"
  [ "$rc" -eq 0 ] && [ "$crashes" -eq 0 ] || status=1
done
exit $status
