#!/usr/bin/env bash
# A one-node Slurm on this machine from Debian's packages (slurm-wlm, munge), the 4-trial smoke
# campaign (campaigns/smoke.yaml) run through it as a job array (cluster/slurm_campaign.sbatch),
# its merged table compared byte for byte with a one-process run, and everything torn down: the
# daemons run from a temporary folder with their own configuration, munge socket and ports, so
# nothing in /etc is changed. Not part of ctest (it starts daemons, as root).
#   sudo bash cluster/slurm_one_node.sh [OUT_DIR]        (default out/slurm_smoke)
#   LOONG=path/to/loong ...                              that binary instead of building one
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-out/slurm_smoke}")
[ "$(id -u)" = 0 ] || { echo "run as root (it starts slurmctld, slurmd and munged)" >&2; exit 1; }
for p in slurm-wlm munge; do
  dpkg -s "$p" >/dev/null 2>&1 || { echo "installing $p"; apt-get install -y "$p" >/dev/null; }
done
if [ -n "${LOONG:-}" ]; then
  loong=$(realpath "$LOONG")
else
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build/release -j2 --target loong >/dev/null
  loong=$PWD/build/release/cli/loong
fi

t=$(mktemp -d /tmp/loong-slurm.XXXXXX)
chmod 755 "$t"
pids=()
teardown() {
  if [ "${ok:-0}" != 1 ]; then
    for f in "$t"/*.out "$t"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
  fi
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do kill "${pids[k]}" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$t"
  echo "slurm: torn down (daemons stopped, $t removed)"
}
trap teardown EXIT

host=$(hostname -s)
mkdir -p "$t/state" "$t/spool"
# munge: its own key and socket.
mungekey --create --keyfile "$t/munge.key" 2>/dev/null ||
  dd if=/dev/urandom of="$t/munge.key" bs=1024 count=1 status=none
chmod 600 "$t/munge.key"
munged --foreground --force --socket="$t/munge.sock" --key-file="$t/munge.key" \
  --pid-file="$t/munged.pid" --log-file="$t/munged.log" --seed-file="$t/munge.seed" \
  >"$t/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$t/munge.sock" ] && break; sleep 0.1; done

cat >"$t/slurm.conf" <<CONF
ClusterName=loongsmoke
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$t/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=smoke Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$t/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" >"$t/slurmctld.out" 2>&1 &
pids+=($!)
sleep 1
slurmd -D -f "$SLURM_CONF" >"$t/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -qx idle && break
  sleep 0.2
done
sinfo

rm -rf "$out"
mkdir -p "$out"
"$loong" campaign jobs campaigns/smoke.yaml --out "$out/slurm" >"$out/jobs.txt"
n=$(wc -l <"$out/jobs.txt")
echo "slurm: $n jobs, sbatch --array=0-$((n - 1))"
start=$(date +%s.%N)
sbatch --wait --array=0-$((n - 1)) --output="$out/slurm-%A_%a.out" \
  cluster/slurm_campaign.sbatch "$out/jobs.txt"
echo "slurm: array finished in $(echo "$(date +%s.%N) - $start" | bc) s"
"$loong" campaign merge "$out/slurm"
"$loong" campaign run campaigns/smoke.yaml --out "$out/one" --quiet
if cmp "$out/slurm/tables.md" "$out/one/tables.md"; then
  echo "slurm: merged table identical to the one-process run (tables.md, byte for byte)"
  ok=1
else
  echo "slurm: merged tables DIFFER" >&2
  exit 1
fi
