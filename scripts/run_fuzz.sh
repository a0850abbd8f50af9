#!/bin/sh
# Runs each libFuzzer target of tests/fuzz for SECONDS from its seed corpus
# (tests/data/fuzz/corpus/<target>, read only; new inputs go to BUILD/corpus/<target>)
# and prints one line per target: executions, coverage (cov), features (ft), corpus
# size, crashes, slow inputs. A crashing input is left in BUILD/artifacts/<target>/:
# copy it to tests/data/fuzz/regressions/<target>/ so that the normal build's replay
# test keeps it.
#
# Timeouts: an input is a finding when it takes more than 1 s. libFuzzer's clock is the
# wall clock, and on a loaded machine (2 cores, a dozen compilers) a process can wait
# longer than that for a core, which would end the run on an input that takes
# microseconds. So the hard limit is -timeout=10 (a true hang still ends the run) and
# every input over 1 s is kept as slow-unit-* (-report_slow_units=1); after the run each
# is replayed alone three times with -timeout=1, and it counts as a timeout only if no
# replay passes.
# Usage: run_fuzz.sh BUILD SECONDS TARGET...
set -u
build=$1
seconds=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
status=0
for target in "$@"; do
  fuzzer="$build/tests/fuzz/hoikit_fuzz_$target"
  corpus="$build/corpus/$target"
  artifacts="$build/artifacts/$target/"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz_$target.log"
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -report_slow_units=1 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$corpus" "$root/tests/data/fuzz/corpus/$target" >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  slowest=$(sed -n 's/^stat::slowest_unit_time_sec: *//p' "$log")
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
  ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
  corp=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\).*/\1/p')
  crashes=$(ls "$artifacts" | grep -v '^slow-unit-' | wc -l)
  slow=0
  timeouts=0
  for unit in "$artifacts"slow-unit-*; do
    [ -f "$unit" ] || continue
    slow=$((slow + 1))
    passed=no
    for attempt in 1 2 3; do
      if "$fuzzer" -timeout=1 -runs=1 "$unit" >/dev/null 2>&1; then passed=yes; break; fi
    done
    [ "$passed" = yes ] || timeouts=$((timeouts + 1))
  done
  echo "fuzz $target: ${runs:-0} executions, cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}," \
    "$crashes crash inputs, slowest input ${slowest:-?} s, $slow inputs over 1 s of which" \
    "$timeouts over 1 s again when replayed alone (exit $rc, log $log)"
  [ "$rc" -eq 0 ] && [ "$crashes" -eq 0 ] && [ "$timeouts" -eq 0 ] || status=1
done
exit $status
