#!/bin/sh
# CLI test of `hoikit device-sim`: the terminal's path first on stdout, --link at it,
# a framed HELLO answered through the link, a clean stop on SIGINT with the JSON
# summary (exit 0, link removed), and the usage errors (exit 2).
# Usage: cli_device_sim_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" device-sim --help
for option in --link --seed --world-steps --steps-per-rev --start-position --noise-n \
  --garble-rate --drop-rate --latency-ms --disconnect-after --stall --json; do
  grep -q -- "$option" "$tmp/out" || fail "--help does not explain $option"
done
expect 2 "$hoikit" device-sim --garble-rate 2
touch "$tmp/file"
expect 2 "$hoikit" device-sim --link "$tmp/file"
grep -q "is not a symbolic link" "$tmp/err" || fail "--link over a file: no clear error"

"$hoikit" device-sim --quiet --json --link "$tmp/box" --start-position 50 \
  >"$tmp/sim.out" 2>"$tmp/sim.err" &
sim=$!
i=0
while [ ! -s "$tmp/sim.out" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
port=$(head -n 1 "$tmp/sim.out")
case "$port" in /dev/pts/*) ;; *) kill $sim; fail "first line is not a terminal: $port" ;; esac
[ -c "$port" ] || { kill $sim; fail "$port is not a character device"; }
[ "$(readlink "$tmp/box")" = "$port" ] || { kill $sim; fail "--link does not point at $port"; }

# One request through the link; the reply is the first line that comes back.
exec 3<>"$tmp/box"
printf '1 HELLO 1*B18E\n' >&3
reply=$(timeout 5 head -n 1 <&3 | tr -d '\r')
exec 3>&-
[ "$reply" = "1 OK hoikit-box 1 0.3.0 SIM-00000001*157B" ] ||
  { kill $sim; fail "HELLO answered '$reply'"; }

kill -INT $sim
wait $sim
rc=$?
[ $rc -eq 0 ] || fail "device-sim exited $rc on SIGINT"
grep -q '"requests": 1' "$tmp/sim.out" || fail "the summary does not count the request"
[ -e "$tmp/box" ] && fail "the link was not removed"
rm -rf "$tmp"
echo "cli device-sim: ok"
