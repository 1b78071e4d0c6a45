#!/usr/bin/env bash
# The workflow on a real Slurm: a single-node cluster on this machine, a tiny target built through
# `--profile profiles/slurm`, its metrics compared with a local build of the same target, and a
# failing rule checked to be reported as failed.  Called by .ci/run; skipped only when
# REPLICATE_SKIP_SLURM=1 (CI does not set it).  docs/cluster.md.
#
# Installs Debian's slurm-wlm and munge with apt-get where missing (apt-get update once first).
# Everything else lives in one temporary folder: munge key and socket, slurm.conf, state, spool,
# logs and pidfiles, the two copies of the workflow.  The daemons (munged, slurmctld, slurmd) run
# as the current user and are stopped by the PIDs in their pidfiles (never by name); the folder is
# removed.  So the machine is left as it was found, apart from the installed packages.
set -euo pipefail

if [ "${REPLICATE_SKIP_SLURM:-}" = "1" ]; then
    echo "slurm: skipped (REPLICATE_SKIP_SLURM=1)"
    exit 0
fi
ROOT=$(cd "$(dirname "$0")/.." && pwd)
PY=${PYTHON:-$(command -v python)}
# Snakemake's own view (every job's block), not the short one of profiles/default: the checks below read
# which rules ran ("rule simulate") from the runs' output (snakemake_logger_plugin_replicate)
export REPLICATE_SNAKEMAKE_LOG=full
TARGET=fig3cd # a stochastic target with two shards under tests/tiny.yaml: 7 jobs
T0=$(date +%s)
say() { echo "slurm [$(($(date +%s) - T0)) s]: $*"; }

SUDO=()
[ "$(id -u)" = 0 ] || SUDO=(sudo -n)
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
    say "installing slurm-wlm and munge"
    "${SUDO[@]}" apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -q slurm-wlm munge >/dev/null
fi
say "$(slurmd -V)"

W=$(mktemp -d /tmp/replicate-slurm.XXXXXX)
PIDS=() # the daemons' PIDs, as their pidfiles gave them once they had started (a daemon removes its
# pidfile when it exits, so they are read at the start, not at the end)
record_pid() { # pidfile
    for _ in $(seq 100); do [ -s "$1" ] && break; sleep 0.05; done
    [ -s "$1" ] || { echo "slurm: no pidfile $1" >&2; exit 1; }
    PIDS=("$(cat "$1")" "${PIDS[@]}")
}
alive() { # pid: running (a daemon whose parent does not reap it stays a zombie: gone for our purposes)
    kill -0 "$1" 2>/dev/null && [ "$(ps -o stat= -p "$1" 2>/dev/null | cut -c1)" != "Z" ]
}
stop_daemons() { # in the reverse order of their start
    local pid
    for pid in "${PIDS[@]}"; do
        kill "$pid" 2>/dev/null || true
        for _ in $(seq 100); do
            alive "$pid" || break
            sleep 0.1
        done
        if alive "$pid"; then
            echo "slurm: daemon $pid did not stop on SIGTERM, sending SIGKILL" >&2
            kill -9 "$pid" 2>/dev/null || true
        fi
    done
}
LOCAL_PID= # the local build running beside a Slurm build (stopped with the daemons)
cleanup() {
    local rc=$?
    if [ -n "$LOCAL_PID" ]; then
        pkill -P "$LOCAL_PID" 2>/dev/null || true
        kill "$LOCAL_PID" 2>/dev/null || true
    fi
    stop_daemons
    if [ $rc -ne 0 ]; then
        for f in slurmctld.log slurmd.log munged.log; do
            [ -f "$W/$f" ] && { echo "----- $f (last lines)"; tail -20 "$W/$f"; }
        done
    fi
    rm -rf "$W"
    exit $rc
}
trap cleanup EXIT

# ---- munge: its own key, socket and pidfile
dd if=/dev/urandom of="$W/munge.key" bs=1024 count=1 status=none
chmod 0400 "$W/munge.key"
chmod 0700 "$W"
munged --force --key-file="$W/munge.key" --socket="$W/munge.sock" --pid-file="$W/munged.pid" \
    --log-file="$W/munged.log" --seed-file="$W/munged.seed"
record_pid "$W/munged.pid"
for _ in $(seq 50); do [ -S "$W/munge.sock" ] && break; sleep 0.1; done

# ---- slurm.conf: one node with this machine's CPUs and memory (less a margin), no cgroups,
# no accounting; ports the kernel picks free
read -r PORT1 PORT2 < <("$PY" -c "
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(('127.0.0.1', 0))
print(*[x.getsockname()[1] for x in s])")
HOST=$(hostname -s)
NODE=$(slurmd -C | head -1)
CPUS=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$NODE")
MEM=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$NODE")
MEM=$((MEM * 9 / 10))
ME=$(id -un)
mkdir -p "$W/state" "$W/spool"
cat >"$W/slurm.conf" <<EOF
ClusterName=replicate-ci
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=$ME
SlurmdUser=$ME
SlurmctldPort=$PORT1
SlurmdPort=$PORT2
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$W/munge.sock
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/slurmctld.pid
SlurmdPidFile=$W/slurmd.pid
SlurmctldLogFile=$W/slurmctld.log
SlurmdLogFile=$W/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
MinJobAge=300
ReturnToService=2
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$W/slurm.conf"
# Inside a Slurm job, snakemake-executor-plugin-slurm-jobstep (0.6.1) removes every SLURM_*
# variable but a few before its nested srun, SLURM_CONF with them; a real cluster keeps slurm.conf
# where srun looks by default (/etc/slurm) or runs configless, so only this harness, whose config
# lives in a temporary folder, needs to hand it on: an srun first on the PATH (which the jobs
# inherit, sbatch --export=ALL) that sets it again.
mkdir -p "$W/bin"
printf '#!/bin/sh\nSLURM_CONF=%s exec %s "$@"\n' "$SLURM_CONF" "$(command -v srun)" >"$W/bin/srun"
chmod +x "$W/bin/srun"
export PATH="$W/bin:$PATH"
slurmctld -f "$SLURM_CONF"
record_pid "$W/slurmctld.pid"
slurmd -f "$SLURM_CONF"
record_pid "$W/slurmd.pid"
for _ in $(seq 150); do
    state=$(sinfo -h -o %T 2>/dev/null || true)
    [ "$state" = "idle" ] && break
    sleep 0.2
done
[ "$state" = "idle" ] || { echo "slurm: the node did not come up (sinfo: '$state')" >&2; exit 1; }
say "single-node cluster up: $HOST, $CPUS CPUs, $MEM MB (sinfo: $state)"

# ---- two copies of this checkout (tracked and untracked-but-not-ignored files): local, slurm
copy() {
    mkdir -p "$1"
    (cd "$ROOT" && git ls-files -z --cached --others --exclude-standard | xargs -0 cp --parents -t "$1")
}
copy "$W/local"
copy "$W/slurm"

# Each local build runs beside its Slurm build (issue 53): the Slurm build mostly waits for the executor's next
# status check (1 s after a submission, then 10 s longer after each check that finds no job finished), so the
# two in turn took the local build's time (~45 s) on top of the Slurm build's.  They share no file.
local_build() { # log, snakemake arguments...: in the background, its PID in LOCAL_PID
    local log=$1
    shift
    (cd "$W/local" && "$PY" -m snakemake --profile profiles/local "$@" --configfile tests/tiny.yaml --quiet >"$log" 2>&1) &
    LOCAL_PID=$!
}
local_done() { # log: wait for the local build, its log's tail where it failed
    wait "$LOCAL_PID" || { tail -30 "$1"; LOCAL_PID=; exit 1; }
    LOCAL_PID=
}

say "local build of $TARGET (tests/tiny.yaml), beside the Slurm build"
local_build "$W/local.log" "$TARGET"

# --slurm-status-command squeue: without accounting sacct fails on every call and the plugin
# would wait for ever; --slurm-no-account: no account to guess; first status check after 1 s
SLURM_FLAGS=(--slurm-status-command squeue --slurm-no-account --slurm-init-seconds-before-status-checks 1)
say "Slurm build of $TARGET"
TS=$(date +%s)
(cd "$W/slurm" && "$PY" -m snakemake --profile profiles/slurm "$TARGET" --configfile tests/tiny.yaml "${SLURM_FLAGS[@]}" \
    >"$W/slurm.log" 2>&1) || {
    tail -40 "$W/slurm.log"
    find "$W/slurm/.snakemake/slurm_logs" -name "*.log" -exec sh -c 'echo "----- $1"; tail -30 "$1"' _ {} \; 2>/dev/null
    exit 1
}
SLURM_S=$(($(date +%s) - TS))
local_done "$W/local.log"
grep -q "sbatch\|Job .* has been submitted with SLURM jobid\|SLURM jobid" "$W/slurm.log" ||
    { echo "slurm: the log shows no submission to Slurm" >&2; tail -40 "$W/slurm.log"; exit 1; }
say "built under Slurm in $SLURM_S s ($(grep -c "SLURM jobid" "$W/slurm.log" || true) Slurm jobs)"

"$PY" - "$W/local/results/metrics/$TARGET.json" "$W/slurm/results/metrics/$TARGET.json" <<'EOF'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["metrics"], "no metrics"
diff = [k for k in a["metrics"] if a["metrics"][k] != b["metrics"].get(k)]
assert not diff and set(a["metrics"]) == set(b["metrics"]), f"metrics differ between the local and the Slurm build: {diff[:5]}"
assert a["seeds"] == b["seeds"] and a["config_hash"] == b["config_hash"], "seeds or config differ"
print(f"slurm: {len(a['metrics'])} metrics of {a['target']} equal to the local build's (seeds and config hash too)")
EOF

# ---- one figure of one named scenario through the profile (issue 23): its runs are the cached
# shards of the build above, its outputs under results/scenarios/<name>/, its metrics a local build's
SCEN=bodylength_exit
say "local and Slurm builds of $TARGET of scenario $SCEN"
local_build "$W/local_scen.log" "$TARGET" --config scenario=$SCEN
TS=$(date +%s)
(cd "$W/slurm" && "$PY" -m snakemake --profile profiles/slurm "$TARGET" --configfile tests/tiny.yaml --config scenario=$SCEN "${SLURM_FLAGS[@]}" \
    >"$W/slurm_scen.log" 2>&1) || {
    tail -40 "$W/slurm_scen.log"
    find "$W/slurm/.snakemake/slurm_logs" -name "*.log" -newer "$W/slurm.log" -exec sh -c 'echo "----- $1"; tail -30 "$1"' _ {} \; 2>/dev/null
    exit 1
}
grep -q "SLURM jobid" "$W/slurm_scen.log" || { echo "slurm: the scenario's build shows no submission to Slurm" >&2; tail -40 "$W/slurm_scen.log"; exit 1; }
if grep -q "rule simulate" "$W/slurm_scen.log"; then
    echo "slurm: the scenario (analysis choices only) simulated again instead of reusing the cached shards" >&2
    exit 1
fi
local_done "$W/local_scen.log"
"$PY" - "$W/local/results/scenarios/$SCEN/metrics/$TARGET.json" "$W/slurm/results/scenarios/$SCEN/metrics/$TARGET.json" <<'EOF'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["metrics"] and a["metrics"] == b["metrics"] and a["seeds"] == b["seeds"], "the scenario's metrics differ between local and Slurm"
print(f"slurm: scenario {sys.argv[1].split('/scenarios/')[1].split('/')[0]}: {len(a['metrics'])} metrics of {a['target']} equal to the local build's")
EOF
say "scenario $SCEN built under Slurm in $(($(date +%s) - TS)) s ($(grep -c "SLURM jobid" "$W/slurm_scen.log" || true) Slurm jobs)"

# ---- the readings search on the tiny config through the profile: its screening batches, its
# checkpoints (the top-up, the calibrated readings, the refinement's second round), the runs they plan
# (simulate_rod jobs that parse the checkpoints' plans) and every evaluation are Slurm jobs; its summary
# is the local build's, byte for byte.  Only with REPLICATE_SLURM_READINGS=1: its 56 Slurm jobs in seven
# checkpoint stages took 520-621 s under Slurm plus ~200 s for the local build, two thirds of the whole
# check and the longest part of CI (docs/cluster.md); CI keeps the figure and the named scenario.
if [ "${REPLICATE_SLURM_READINGS:-0}" = "1" ]; then
    say "local and Slurm builds of the readings search (tests/tiny.yaml)"
    (cd "$W/local" && "$PY" -m snakemake --profile profiles/local readings --configfile tests/tiny.yaml --quiet >"$W/local_readings.log" 2>&1) ||
        { tail -30 "$W/local_readings.log"; exit 1; }
    TS=$(date +%s)
    (cd "$W/slurm" && "$PY" -m snakemake --profile profiles/slurm readings --configfile tests/tiny.yaml "${SLURM_FLAGS[@]}" \
        >"$W/slurm_readings.log" 2>&1) || {
        tail -40 "$W/slurm_readings.log"
        find "$W/slurm/.snakemake/slurm_logs" -name "*.log" -newer "$W/slurm_scen.log" -exec sh -c 'echo "----- $1"; tail -30 "$1"' _ {} \; 2>/dev/null
        exit 1
    }
    for rule in readings_screen_s0 readings_topup readings_rescreen readings_calibrated readings_refine readings_refine_more readings_refine2 simulate_rod; do
        grep -q "rule_$rule" "$W/slurm_readings.log" || { echo "slurm: no Slurm job of rule $rule in the readings build" >&2; exit 1; }
    done
    cmp "$W/local/results/readings/summary.md" "$W/slurm/results/readings/summary.md" ||
        { echo "slurm: the readings summary differs between the local and the Slurm build" >&2; exit 1; }
    say "readings search built under Slurm in $(($(date +%s) - TS)) s ($(grep -c "SLURM jobid" "$W/slurm_readings.log" || true) Slurm jobs), summary equal to the local build's"
else
    say "readings search under Slurm: skipped (set REPLICATE_SLURM_READINGS=1 to run it)"
fi

# ---- a rule that fails is reported as failed
mkdir -p "$W/fail"
cat >"$W/fail/Snakefile" <<'EOF'
rule all:
    input:
        "ok.txt",
        "never.txt",


rule ok:
    output:
        "ok.txt",
    shell:
        "echo ok > {output}"


rule fails:
    output:
        "never.txt",
    shell:
        "echo 'this rule fails on purpose' >&2; exit 3"
EOF
set +e
(cd "$W/fail" && "$PY" -m snakemake --profile "$ROOT/profiles/slurm" "${SLURM_FLAGS[@]}" >"$W/fail.log" 2>&1)
rc=$?
set -e
[ $rc -ne 0 ] || { echo "slurm: a failing rule was not reported: snakemake exited 0" >&2; tail -30 "$W/fail.log"; exit 1; }
grep -q "Error in rule fails" "$W/fail.log" || { echo "slurm: no 'Error in rule fails' in the log" >&2; tail -30 "$W/fail.log"; exit 1; }
grep -q "SLURM-job '[0-9]*' failed" "$W/fail.log" || { echo "slurm: the failure was not Slurm's job" >&2; tail -30 "$W/fail.log"; exit 1; }
[ -f "$W/fail/ok.txt" ] && [ ! -f "$W/fail/never.txt" ] || { echo "slurm: unexpected outputs of the failing workflow" >&2; exit 1; }
say "the failing rule was reported as failed (exit $rc, 'Error in rule fails')"

stop_daemons
for pid in "${PIDS[@]}"; do
    if alive "$pid"; then
        echo "slurm: daemon $pid still running" >&2
        exit 1
    fi
done
say "daemons stopped; done in $(($(date +%s) - T0)) s (Slurm build $SLURM_S s)"
