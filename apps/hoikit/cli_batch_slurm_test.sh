#!/bin/sh
# CLI test of `hoikit batch --slurm` on a one-node Slurm cluster this test starts
# (munged, slurmctld, slurmd from Debian, configured in $tmp, stopped at the end):
# 6 sessions through job arrays give the files a plain `hoikit run` gives (byte for byte
# but for the session path and timings in the JSON summaries)
# and a table equal to a local batch's; a broken session is reported with its log and
# resubmitted alone after the fix; a refused submission is an error naming why. Skips
# (77) without Slurm or when not root.
# Usage: cli_batch_slurm_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
for tool in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" >/dev/null 2>&1 || [ -x "/usr/sbin/$tool" ] ||
    { echo "skip: $tool is not installed (scripts/setup.sh installs Slurm)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "skip: the test cluster runs its daemons as root"; exit 77; }
rm -rf "$tmp"
mkdir -p "$tmp/slurm/state" "$tmp/slurm/spool" "$tmp/slurm/log"
. "$(dirname "$0")/cli_test_lib.sh"
. "$(dirname "$0")/cli_batch_lib.sh"
PATH=$PATH:/usr/sbin
c=$tmp/slurm

# Two free TCP ports for slurmctld and slurmd.
ports=$(/usr/bin/python3 -c 'import socket
s=[socket.socket() for _ in range(2)]
[x.bind(("127.0.0.1", 0)) for x in s]
print(" ".join(str(x.getsockname()[1]) for x in s))')
ctld_port=${ports% *}
d_port=${ports#* }
host=$(hostname)
dd if=/dev/urandom of="$c/munge.key" bs=1024 count=1 2>/dev/null
chmod 600 "$c/munge.key"
cat >"$c/slurm.conf" <<CONF
ClusterName=hoikit-test
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$c/munge.sock
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$c/state
SlurmdSpoolDir=$c/spool
SlurmctldPidFile=$c/slurmctld.pid
SlurmdPidFile=$c/slurmd.pid
SlurmctldLogFile=$c/log/slurmctld.log
SlurmdLogFile=$c/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=sched_min_interval=100000
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$c/slurm.conf"
stop_cluster() {
  scontrol shutdown >/dev/null 2>&1
  sleep 1
  for pidfile in "$c/slurmd.pid" "$c/slurmctld.pid" "$c/munged.pid"; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null
  done
  munged -s -S "$c/munge.sock" >/dev/null 2>&1
}
trap stop_cluster EXIT
munged -f -S "$c/munge.sock" --key-file="$c/munge.key" --log-file="$c/log/munged.log" \
  --pid-file="$c/munged.pid" --seed-file="$c/munged.seed" || fail "munged did not start"
slurmctld -i || fail "slurmctld did not start: $(tail -3 "$c/log/slurmctld.log")"
slurmd || fail "slurmd did not start: $(tail -3 "$c/log/slurmd.log")"
n=0
until sinfo -h -o %T 2>/dev/null | grep -q idle; do
  n=$((n + 1))
  [ "$n" -lt 100 ] || fail "the node never became idle: $(tail -3 "$c/log/slurmctld.log")"
  sleep 0.2
done

make_sessions 6
sessions="$tmp/s1 $tmp/s2 $tmp/s3 $tmp/s4 $tmp/s5 $tmp/s6"
mv "$tmp/s4/session.yaml" "$tmp/s4.yaml"  # s4 is broken
# shellcheck disable=SC2086
expect 3 "$hoikit" batch calibrate,locate,track $sessions --slurm --work "$tmp/w" \
  --poll 0.3 --out "$tmp/slurm.csv"
grep -q "^failed .*s4 .*\[calibrate: exit 3\]" "$tmp/out" || fail "s4 not reported: $(cat "$tmp/out")"
grep -q "session.yaml" "$tmp/out" || fail "no log tail: $(cat "$tmp/out")"
grep -q "5 ok, 0 skipped (up to date), 1 failed" "$tmp/out" || fail "counts: $(cat "$tmp/out")"
[ "$(wc -l <"$tmp/w/sessions.txt")" -eq 6 ] || fail "not 6 tasks"
for s in s1 s2 s3 s5 s6; do same_results "$tmp/$s"; done

mv "$tmp/s4.yaml" "$tmp/s4/session.yaml"  # the fix: only s4 is submitted again
# shellcheck disable=SC2086
expect 0 "$hoikit" batch calibrate,locate,track $sessions --slurm --work "$tmp/w" \
  --poll 0.3 --out "$tmp/slurm.csv"
[ "$(cat "$tmp/w/sessions.txt")" = "$tmp/s4" ] || fail "resubmitted: $(cat "$tmp/w/sessions.txt")"
grep -q "1 ok, 5 skipped (up to date), 0 failed" "$tmp/out" || fail "counts: $(cat "$tmp/out")"
same_results "$tmp/s4"

# A submission Slurm refuses is an I/O error with sbatch's own words.
expect 4 "$hoikit" batch run "$tmp/s1" --force --slurm --partition nowhere --work "$tmp/w2"
err_has "sbatch refused the job array"
err_has "nowhere"

# The same batch on this machine (fresh copies) gives the same figures.
for i in 1 2 3 4 5 6; do cp -r "$tmp/base" "$tmp/l$i"; done
expect 0 "$hoikit" batch --quiet calibrate,locate,track "$tmp"/l[1-6] --jobs 2 \
  --out "$tmp/local.csv"
[ "$(table_figures "$tmp/slurm.csv" | sed 's/^skipped/ok/')" = "$(table_figures "$tmp/local.csv")" ] ||
  fail "the Slurm and local tables differ"
rm -rf "$tmp"
echo "cli batch slurm: ok"
