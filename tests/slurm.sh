#!/bin/bash
# slurm.sh: scripts/sweep-slurm on a real single-node Slurm.  Starts a
# private munged, slurmctld and slurmd (Debian's munge and slurm-wlm: own
# key, socket, config, spool and ports in a temporary folder; nothing in
# /etc is touched), submits a 4-task array plus the merge job, compares the
# merged file with the unsharded sweep, deletes one shard and resubmits
# (only that shard is redone), submits a 1-based array by hand, and stops
# the daemons by PID.  Needs root (the daemons run as root); skips with a
# clear line otherwise.  .ci/run runs it.
#   top_srcdir=. WCFIT=_build/src/wcfit tests/slurm.sh
set -u
: "${top_srcdir:?}" "${WCFIT:?}"
if [ "$(id -u)" -ne 0 ]; then
    echo "SKIP: tests/slurm.sh needs root to start munged, slurmctld and slurmd"
    exit 77
fi
for c in munged slurmctld slurmd sbatch squeue sinfo; do
    command -v "$c" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin
    command -v "$c" >/dev/null 2>&1 || { echo "FAIL: $c not found (apt-get install munge slurm-wlm)"; exit 1; }
done
. "$top_srcdir/tests/lib.sh"
chmod 700 "$tmp"
WCFIT=$(cd "$(dirname "$WCFIT")" && pwd)/$(basename "$WCFIT")
model="$top_srcdir/params/foam.yaml"
host=$(hostname -s)
pids=()
stop() {
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
    for p in "${pids[@]}"; do
        for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$p" 2>/dev/null
    done
    rm -rf "$tmp"
}
trap stop EXIT
die() { echo "FAIL: $*"; for f in "$tmp"/*.log; do echo "== $f"; tail -n 20 "$f"; done; exit 1; }

# munge: a private key and socket
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$tmp/munge.key"
mkdir -m 700 "$tmp/munge"
munged --force --key-file="$tmp/munge.key" --socket="$tmp/munge/sock" \
    --pid-file="$tmp/munge/pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/seed" ||
    die "munged did not start"
for _ in $(seq 50); do [ -s "$tmp/munge/pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/munge/pid")")
munge --socket="$tmp/munge/sock" -n | unmunge --socket="$tmp/munge/sock" >/dev/null || die "munge does not work"

# slurm: private config, spool, state and ports
mkdir -p "$tmp/ctld" "$tmp/d"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=wcfittest
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/sock
CredType=cred/munge
StateSaveLocation=$tmp/ctld
SlurmdSpoolDir=$tmp/d
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/backfill
NodeName=$host NodeAddr=localhost CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -i >>"$tmp/slurmctld.log" 2>&1 &
pids+=("$!")
slurmd -D >>"$tmp/slurmd.log" 2>&1 &
pids+=("$!")
up=0
for _ in $(seq 120); do
    if sinfo -h -o '%T' 2>/dev/null | grep -q '^idle'; then up=1; break; fi
    sleep 0.5
done
[ "$up" = 1 ] || die "the node did not come up: $(sinfo 2>&1)"
ok

wait_jobs() { # until none of the jobs is queued or running
    for _ in $(seq 600); do
        [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
        sleep 0.5
    done
    die "jobs $1 did not finish: $(squeue 2>&1)"
}

kc="--vary cushion.k=1e4:1e6:13:log --vary cushion.c=1e2:1e4:9:log"
# shellcheck disable=SC2086
"$WCFIT" sweep "$model" $kc -o "$tmp/all.csv" || die "unsharded sweep"
cd "$tmp" || exit 1
# shellcheck disable=SC2086
WCFIT="$WCFIT" bash "$top_srcdir/scripts/sweep-slurm" submit -n 4 --merge "$tmp/runs" "$model" $kc >"$tmp/submit.out" 2>&1 ||
    die "submit: $(cat "$tmp/submit.out")"
array=$(sed -n 's/^sweep-slurm: array job \([0-9]*\) .*/\1/p' "$tmp/submit.out")
merge=$(sed -n 's/^sweep-slurm: merge job \([0-9]*\) .*/\1/p' "$tmp/submit.out")
[ -n "$array" ] && [ -n "$merge" ] && ok || die "job ids: $(cat "$tmp/submit.out")"
wait_jobs "$array,$merge"
cmp -s "$tmp/runs/sweep.csv" "$tmp/all.csv" && ok || die "merged Slurm sweep differs from the unsharded one"
[ "$(ls "$tmp"/runs/slurm-"$array"_*.log | wc -l)" -eq 4 ] && ok || bad "task logs"

# delete one shard and resubmit: only it is computed again
touch -d '2001-01-01' "$tmp"/runs/shard-*-of-4.csv
rm "$tmp/runs/shard-2-of-4.csv" "$tmp/runs/sweep.csv"
# shellcheck disable=SC2086
WCFIT="$WCFIT" bash "$top_srcdir/scripts/sweep-slurm" submit -n 4 --merge "$tmp/runs" "$model" $kc >"$tmp/submit2.out" 2>&1 ||
    die "resubmit: $(cat "$tmp/submit2.out")"
array=$(sed -n 's/^sweep-slurm: array job \([0-9]*\) .*/\1/p' "$tmp/submit2.out")
merge=$(sed -n 's/^sweep-slurm: merge job \([0-9]*\) .*/\1/p' "$tmp/submit2.out")
wait_jobs "$array,$merge"
cmp -s "$tmp/runs/sweep.csv" "$tmp/all.csv" && ok || die "resubmitted sweep differs"
for i in 0 1 3; do
    [ "$(date -r "$tmp/runs/shard-$i-of-4.csv" +%Y)" = 2001 ] && ok || bad "shard $i was redone"
done
[ "$(date -r "$tmp/runs/shard-2-of-4.csv" +%Y)" != 2001 ] && ok || bad "shard 2 was not redone"

# another sweep into the same OUTDIR is refused before anything is submitted
expect "submit another sweep" 2 env WCFIT="$WCFIT" bash "$top_srcdir/scripts/sweep-slurm" submit -n 4 "$tmp/runs" "$model" --vary cushion.k=1e4:1e6:5:log
grep -q "holds another sweep" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"

# a 1-based array submitted by hand, merged by the merge mode
# shellcheck disable=SC2086
job=$(WCFIT="$WCFIT" sbatch --parsable --export=ALL --array=1-3 --output="$tmp/one-%A_%a.log" \
    "$top_srcdir/scripts/sweep-slurm" "$tmp/one" "$model" $kc) || die "sbatch 1-based"
wait_jobs "${job%%;*}"
expect "merge of the 1-based array" 0 env WCFIT="$WCFIT" bash "$top_srcdir/scripts/sweep-slurm" merge "$tmp/one" 3
cmp -s "$tmp/one/sweep.csv" "$tmp/all.csv" && ok || die "1-based array differs"

cd "$top_srcdir" || exit 1
finish
