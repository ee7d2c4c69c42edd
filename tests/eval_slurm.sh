#!/usr/bin/env bash
# A real Slurm sweep on a one-node cluster started here: munged (a root-owned
# key, a socket of its own), slurmctld and slurmd on 127.0.0.1 with ports of
# their own and every state file in a temporary folder. scripts/eval-slurm.sh
# submits a 4-task array of a 20-arena sweep and its dependent merge; the
# merged JSON must equal, byte for byte, the same sweep run on this machine
# with --jobs 2. The oracle drives (no camera: ~10 ms a run), so the test is
# about the distribution, not the mission; it takes 3-8 s.
#
# Skips (exit 77) with the reason when Slurm or munge is not installed or the
# test does not run as root (slurmd starts jobs as their user). Debian:
#   apt-get install --no-install-recommends slurmctld slurmd slurm-client munge
# Usage: tests/eval_slurm.sh ROBOCOP_EXE   (a ctest)
set -uo pipefail
exe="$(readlink -f "${1:?usage: $0 ROBOCOP_EXE}")"
root="$(cd "$(dirname "$0")/.." && pwd)"
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; for f in "$tmp"/*.log "$tmp"/out/*.log; do [ -s "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done; exit 1; }

for bin in munged mungekey slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$bin" >/dev/null || PATH="$PATH:/usr/sbin" command -v "$bin" >/dev/null ||
    skip "$bin not found; install slurmctld slurmd slurm-client munge to run this test"
done
export PATH="$PATH:/usr/sbin"
[ "$(id -u)" = 0 ] || skip "needs root (slurmd runs the jobs as their user)"

# Ports of our own, so that another cluster (or another run of this test) on the machine does not answer.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
base=$((20000 + ($$ % 20000)))
while ! port_free "$base" || ! port_free $((base + 1)); do base=$((base + 2)); done

tmp="$(mktemp -d)"
chmod 755 "$tmp"  # munged wants its socket's folders searchable by all
pids=()
cleanup() {
  for ((k = ${#pids[@]} - 1; k >= 0; --k)); do kill "${pids[k]}" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT

mkdir -p "$tmp/state" "$tmp/spool" "$tmp/out"
mungekey -c -k "$tmp/munge.key" >/dev/null 2>&1 || skip "mungekey cannot make a key"
chmod 600 "$tmp/munge.key"
munged -F -S "$tmp/munge.sock" --key-file="$tmp/munge.key" --pid-file="$tmp/munged.pid" \
  --seed-file="$tmp/munge.seed" --log-file="$tmp/munged.log" 2>>"$tmp/munged.log" &
pids+=($!)
node="$(hostname -s)"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=robocoptest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SchedulerParameters=batch_sched_delay=0
MinJobAge=600
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
for _ in $(seq 50); do [ -S "$tmp/munge.sock" ] && break; sleep 0.1; done
[ -S "$tmp/munge.sock" ] || fail "munged did not start"
slurmctld -D -c -f "$SLURM_CONF" >>"$tmp/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >>"$tmp/slurmd.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %t 2>/dev/null | grep -q idle || fail "the node did not become idle: $(sinfo 2>&1)"

sweep=(--arenas 20 --seed 3 --rooms 2 --controller oracle)
submitted="$(bash "$root/scripts/eval-slurm.sh" -k 4 -d "$tmp/out" -e "$exe" -- "${sweep[@]}")" ||
  fail "eval-slurm.sh did not submit: $submitted"
merge_job="$(echo "$submitted" | awk '/^merge /{print $2}')"
[ -n "$merge_job" ] || fail "no merge job id in: $submitted"
state=""
for _ in $(seq 600); do
  state="$(scontrol show job "$merge_job" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2)"
  case "$state" in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) break ;; esac
  sleep 0.1
done
[ "$state" = COMPLETED ] || fail "merge job $merge_job ended $state"
for i in 0 1 2 3; do [ -s "$tmp/out/shard-$i.json" ] || fail "shard $i wrote no file"; done

"$exe" eval "${sweep[@]}" --jobs 2 --progress off --json >"$tmp/whole.json" || fail "the single-machine run failed"
cmp "$tmp/out/sweep.json" "$tmp/whole.json" || fail "the merged Slurm sweep differs from the --jobs 2 run"
grep -q '"runs": 20,' "$tmp/whole.json" || fail "the sweep does not hold 20 runs"
grep -q '"throughput"' "$tmp/out/shard-0.json" || fail "a shard's file has no throughput"
echo "ok: 4 Slurm array tasks + merge (job $merge_job) = the --jobs 2 run, byte for byte"
