#!/usr/bin/env bash
# Run the tiny test study through a real single-node SLURM cluster on this machine and
# check it against a local run of the same config. Needs root (it writes
# /etc/slurm/slurm.conf, which the job-step plugin requires) and Debian's slurmctld,
# slurmd, slurm-client and munge (installed here if missing). Starts munged, slurmctld
# and slurmd by hand, stops every daemon it started by PID on exit.
#
#   bash tests/slurm/run_slurm_test.sh        (from the repository, venv active)
#   LOCAL_STUDY=DIR bash tests/slurm/run_slurm_test.sh   (against a tiny study in DIR)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
PY=${PYTHON:-python}

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurmctld slurmd slurm-client munge
fi
"$PY" -m pip install -q snakemake-executor-plugin-slurm

TMP=$(mktemp -d /tmp/eg-slurm.XXXXXX)
PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  sleep 1
  for pid in "${PIDS[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

# munge: a key of our own, a socket in TMP
mkdir -p "$TMP/munge" /etc/munge /run/munge
[ -s /etc/munge/munge.key ] || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2>/dev/null
chmod 400 /etc/munge/munge.key
munged --force --foreground --socket=/run/munge/munge.socket.2 --pid-file="$TMP/munge/munged.pid" \
  --log-file="$TMP/munge/munged.log" --seed-file="$TMP/munge/seed" &
PIDS+=($!)
for _ in $(seq 50); do munge -n >/dev/null 2>&1 && break; sleep 0.2; done
munge -n | unmunge >/dev/null

HOST=$(hostname -s)
NODE=$(slurmd -C | head -1)  # NodeName=... CPUs=... RealMemory=...
mkdir -p /etc/slurm "$TMP/state" "$TMP/spool"
[ -f /etc/slurm/slurm.conf ] && cp /etc/slurm/slurm.conf "$TMP/slurm.conf.orig"
cat > /etc/slurm/slurm.conf <<CONF
ClusterName=elastogranular
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MinJobAge=86400
StateSaveLocation=$TMP/state
SlurmdSpoolDir=$TMP/spool
SlurmctldPidFile=$TMP/slurmctld.pid
SlurmdPidFile=$TMP/slurmd.pid
SlurmctldLogFile=$TMP/slurmctld.log
SlurmdLogFile=$TMP/slurmd.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
$NODE State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i &
PIDS+=($!)
sleep 2
slurmd -D &
PIDS+=($!)
for _ in $(seq 60); do sinfo -h -o %T 2>/dev/null | grep -qE '^idle' && break; sleep 1; done
sinfo

study() {  # $1: workdir; rest: extra snakemake args
  local wd=$1; shift
  mkdir -p "$wd"
  cp -r "$ROOT/config" "$wd/config"
  (cd "$wd" && "$PY" -m snakemake -s "$ROOT/Snakefile" --configfile config/test.yaml "$@")
}
# LOCAL_STUDY: a tiny study already run here (tests/tiny_study.py DIR), compared against
# instead of running it again
t0=$(date +%s)
if [ -n "${LOCAL_STUDY:-}" ]; then
  LOCAL=$LOCAL_STUDY
else
  LOCAL=$TMP/local
  study "$LOCAL" --cores 2 -q > "$TMP/local.log" 2>&1
fi
t1=$(date +%s)
study "$TMP/slurm" --workflow-profile "$ROOT/workflow/profiles/slurm" > "$TMP/slurm.log" 2>&1 || {
  tail -50 "$TMP/slurm.log"; tail -20 "$TMP/slurmctld.log"; exit 1; }
t2=$(date +%s)

n_ids=$(grep -cE "SLURM jobid [0-9]+" "$TMP/slurm.log" || true)
echo "local study: $((t1 - t0)) s; SLURM study: $((t2 - t1)) s; SLURM job ids in log: $n_ids"
[ "$n_ids" -ge 8 ] || { echo "FAIL: expected >= 8 SLURM submissions"; exit 1; }
"$PY" - "$LOCAL/results/test/heights.nc" "$TMP/slurm/results/test/heights.nc" <<'PYCODE'
import sys
import numpy as np
import xarray as xr
a, b = (xr.open_dataset(p) for p in sys.argv[1:3])
# refined spacings: a seed not run at another seed's spacing is 'not run' in both
assert np.isin(b["status"].values, ["ok", "not run"]).all(), b["status"].values
assert (a["status"].values == b["status"].values).all()
assert (a["round"].values == b["round"].values).all()
np.testing.assert_array_equal(a["H_f"].values, b["H_f"].values)
np.testing.assert_array_equal(a["H_i"].values, b["H_i"].values)
print("SLURM outputs match the local run:", a["H_f_over_H_i"].values.ravel().round(3))
PYCODE
[ -f "$TMP/slurm.conf.orig" ] && cp "$TMP/slurm.conf.orig" /etc/slurm/slurm.conf
echo "slurm: 1 passed, 0 failed"
