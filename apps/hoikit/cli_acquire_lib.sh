# Shared by the acquire CLI tests (sourced after cli_test_lib.sh; the script sets
# $hoikit, $tmp and $here): `start_sim NAME WORLD_STEPS STEPS_PER_REV [device-sim
# options]` starts `hoikit device-sim` with its link at $tmp/NAME (pid in $sim, output
# in $tmp/NAME.sim), `stop_sim` ends it (SIGTERM: it prints its summary);
# `start_port NAME MODE` a pseudo-terminal that is not a box (cli_acquire_port.py),
# `stop_ports` ends those. Everything started is ended on exit.

sim=""
ports=""
wait_link() {  # wait_link PATH LOG: until the link exists (10 s)
  i=0
  while [ ! -e "$1" ]; do
    i=$((i + 1))
    [ "$i" -gt 200 ] && fail "$1 did not appear: $(cat "$2")"
    sleep 0.05
  done
}
start_sim() {
  name=$1
  world_steps=$2
  per_rev=$3
  shift 3
  "$hoikit" device-sim --quiet --json --link "$tmp/$name" --seed 1 \
    --world-steps "$world_steps" --steps-per-rev "$per_rev" --start-position 50 "$@" \
    >"$tmp/$name.sim" 2>"$tmp/$name.sim.err" &
  sim="$sim $!"
  wait_link "$tmp/$name" "$tmp/$name.sim.err"
}
stop_sim() {  # stop_sim: every device-sim started
  for p in $sim; do kill "$p" 2>/dev/null; done
  for p in $sim; do wait "$p" 2>/dev/null; done
  sim=""
}
start_port() {
  /usr/bin/python3 "$here/cli_acquire_port.py" "$tmp/$1" "$2" 2>"$tmp/$1.err" &
  ports="$ports $!"
  wait_link "$tmp/$1" "$tmp/$1.err"
}
stop_ports() {
  for p in $ports; do kill "$p" 2>/dev/null; done
  for p in $ports; do wait "$p" 2>/dev/null; done
  ports=""
}
trap 'for p in $sim $ports; do kill "$p" 2>/dev/null; done' EXIT
