#!/usr/bin/env bash
# The tiny configuration through a real one-node SLURM cluster, against a local run.
#
#   benchmarks/slurm_onenode.sh [WORKDIR] [-- extra snakemake arguments for both runs]
#
# As root on a Debian 12 machine without Slurm and without systemd (a container, a VM):
#  1. runs `snakemake -j$(nproc) figures --configfile conf/pipeline/tiny.yaml` locally in
#     WORKDIR/local (before any Slurm package is installed: they slow every Snakemake start);
#  2. installs slurmctld slurmd slurm-client munge (Debian packages, --no-install-recommends),
#     writes a one-node slurm.conf (this machine's CPUs, 90 % of its memory) and starts
#     munged, slurmctld and slurmd by hand;
#  3. runs the same target through `--profile profiles/slurm` in WORKDIR/slurm (with
#     --slurm-status-command squeue: no accounting database here) and counts the SLURM jobs
#     and the jobs run locally (localrules), from the sbatch calls it logs;
#  4. checks that a dry run afterwards plans nothing, and compares every variable of every
#     NetCDF output, Table 1, the report and the figures' pixels with the local run
#     (benchmarks/compare_outputs.py);
#  5. ALWAYS (trap, also on failure or Ctrl-C): stops the daemons by the PIDs in their
#     pidfiles, removes the pidfiles, purges exactly the packages this script installed and
#     the users, directories and files it created. Installed Slurm packages make every
#     Snakemake start about 9 s slower on the machine (the plugin runs `scontrol`).
# Refuses to run if any of the packages is already installed or a daemon already runs.
# SLURM_ONENODE_TARGETS="<targets>" replaces the target `figures` in every run.
# SLURM_ONENODE_LOCAL=<dir> reuses the working directory of a local run made earlier with
# the same checkout and arguments (step 1 skipped; its wall time is then not measured here).
# The venv of this checkout (make env) runs both routes; the jobs use the same one.
set -euo pipefail

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
WORK=/tmp/gearpipe-slurm-$$
if [[ $# -gt 0 && $1 != "--" ]]; then WORK=$1; shift; fi
if [[ ${1:-} == "--" ]]; then shift; fi
EXTRA=("$@")
PKGS=(slurmctld slurmd slurm-client munge)
VENV=$REPO/.venv
TINY=$REPO/conf/pipeline/tiny.yaml
TIMEOUT=${SLURM_ONENODE_TIMEOUT:-3600}   # seconds for each Snakemake run
read -r -a TARGETS <<<"${SLURM_ONENODE_TARGETS:-figures}"

say() { printf '[slurm_onenode %s] %s\n' "$(date -u +%H:%M:%S)" "$*"; }
die() { say "error: $*" >&2; exit 1; }

[[ $(id -u) -eq 0 ]] || die "run as root (it installs and removes Debian packages)"
[[ -x $VENV/bin/snakemake ]] || die "no $VENV: run 'make env' first"
command -v apt-get >/dev/null || die "needs apt-get (Debian)"
for p in "${PKGS[@]}"; do
    if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
        die "$p is already installed: this script only runs where it can remove what it installs"
    fi
done
for d in slurmctld slurmd munged; do
    pgrep -x "$d" >/dev/null && die "a $d is already running"
done
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
[[ -e $WORK/local || -e $WORK/slurm ]] && die "$WORK already holds local/ or slurm/"
mkdir -p "$WORK/local" "$WORK/slurm"

# --- what exists before: everything else is removed afterwards -------------------------
dpkg-query -W -f='${Package}\n' | sort > "$WORK/packages.before"
CREATED_PATHS=()
for f in /etc/slurm /etc/munge /var/lib/slurm /var/log/slurm /var/lib/munge /var/log/munge \
         /run/munge /var/spool/slurmd /usr/sbin/policy-rc.d; do
    [[ -e $f ]] || CREATED_PATHS+=("$f")
done
CREATED_USERS=()
for u in slurm munge; do getent passwd "$u" >/dev/null || CREATED_USERS+=("$u"); done
PIDFILES=(/run/slurmd.pid /run/slurmctld.pid /run/munge/munged.pid)
for f in "${PIDFILES[@]}"; do [[ -e $f ]] && die "stale pidfile $f: remove it first"; done

stop_pidfile() {  # stop one daemon by the PID in its pidfile, then remove the pidfile
    local f=$1 pid i
    [[ -s $f ]] || { rm -f "$f"; return 0; }
    pid=$(cat "$f")
    if kill -0 "$pid" 2>/dev/null; then
        kill "$pid" || true
        for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
        kill -0 "$pid" 2>/dev/null && { say "PID $pid ($f) still up: SIGKILL"; kill -9 "$pid" || true; }
    fi
    rm -f "$f"
}

cleanup() {
    local rc=$?
    set +e
    trap - EXIT INT TERM
    say "teardown (exit status $rc)"
    for f in "${PIDFILES[@]}"; do stop_pidfile "$f"; done
    dpkg-query -W -f='${Package}\n' | sort > "$WORK/packages.after"
    mapfile -t NEW < <(comm -13 "$WORK/packages.before" "$WORK/packages.after")
    if ((${#NEW[@]})); then
        say "purging the ${#NEW[@]} packages installed here: ${NEW[*]}"
        DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq "${NEW[@]}" >"$WORK/apt-purge.log" 2>&1 \
            || say "apt-get purge failed: see $WORK/apt-purge.log"
    fi
    for u in "${CREATED_USERS[@]}"; do
        getent passwd "$u" >/dev/null && userdel "$u" 2>/dev/null
        getent group "$u" >/dev/null && groupdel "$u" 2>/dev/null
    done
    for f in "${CREATED_PATHS[@]}"; do rm -rf "$f"; done
    local left
    left=$(dpkg-query -W -f='${Package} ${Status}\n' "${PKGS[@]}" 2>/dev/null | grep -c ' installed$')
    say "left installed: $left of ${PKGS[*]}; sbatch on PATH: $(command -v sbatch || echo no)"
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

cd "$WORK"
unset NUMBA_CACHE_DIR                 # each working directory compiles its own cache
export PATH=$VENV/bin:$PATH VIRTUAL_ENV=$VENV    # the activated project venv
SNAKE=(snakemake --snakefile "$REPO/Snakefile" --configfile "$TINY")

# --- 1. the local run ----------------------------------------------------------------
LOCAL=$WORK/local
if [[ -n ${SLURM_ONENODE_LOCAL:-} ]]; then
    LOCAL=$(cd "$SLURM_ONENODE_LOCAL" && pwd)
    say "reusing the local run in $LOCAL"
    T_LOCAL=nan
    N_LOCAL="(not rerun)"
else
    say "local run: snakemake -j$(nproc) ${TARGETS[*]} (tiny) in $LOCAL"
    t0=$(date +%s.%N)
    timeout -s INT "$TIMEOUT" "${SNAKE[@]}" --directory "$LOCAL" -j"$(nproc)" "${EXTRA[@]}" \
        -- "${TARGETS[@]}" >"$WORK/local.log" 2>&1 || die "local run failed: $WORK/local.log"
    T_LOCAL=$(echo "$(date +%s.%N) - $t0" | bc)
    N_LOCAL=$(grep -c '^Finished jobid: ' "$WORK/local.log" || true)
fi

# --- 2. the cluster ------------------------------------------------------------------
say "installing ${PKGS[*]}"
t0=$(date +%s.%N)
if [[ ! -e /usr/sbin/policy-rc.d ]]; then  # the packages' scripts must not start daemons
    printf '#!/bin/sh\nexit 101\n' > /usr/sbin/policy-rc.d
    chmod +x /usr/sbin/policy-rc.d
fi
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${PKGS[@]}" \
    >"$WORK/apt-install.log" 2>&1 || die "apt-get install failed: $WORK/apt-install.log"
[[ " ${CREATED_PATHS[*]} " == *" /usr/sbin/policy-rc.d "* ]] && rm -f /usr/sbin/policy-rc.d
N_PKGS=$(comm -13 "$WORK/packages.before" <(dpkg-query -W -f='${Package}\n' | sort) | wc -l)

NCPU=$(nproc)
MEM=$(free -m | awk '/^Mem:/ {print int($2 * 0.9)}')
mkdir -p /etc/slurm /var/lib/slurm/slurmctld /var/lib/slurm/slurmd /var/log/slurm /run/munge
chown slurm:slurm /var/lib/slurm/slurmctld /var/log/slurm
chown munge:munge /run/munge
cat > /etc/slurm/slurm.conf <<EOF
# one-node cluster of benchmarks/slurm_onenode.sh (removed afterwards)
ClusterName=gearpipe
SlurmctldHost=localhost
SlurmUser=slurm
AuthType=auth/munge
StateSaveLocation=/var/lib/slurm/slurmctld
SlurmdSpoolDir=/var/lib/slurm/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=$((MEM / NCPU))
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=localhost CPUs=$NCPU RealMemory=$MEM State=UNKNOWN
PartitionName=main Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
[[ -s /etc/munge/munge.key ]] || { mungekey --create --keyfile=/etc/munge/munge.key; }
chown munge:munge /etc/munge/munge.key
chmod 400 /etc/munge/munge.key
runuser -u munge -- /usr/sbin/munged
for i in $(seq 20); do [[ -s /run/munge/munged.pid ]] && break; sleep 0.5; done
[[ -s /run/munge/munged.pid ]] || pgrep -u munge -x munged > /run/munge/munged.pid \
    || die "munged did not start"
slurmctld
slurmd -N localhost
for i in $(seq 60); do
    state=$(sinfo -h -N -o %T 2>/dev/null || true)
    [[ $state == idle ]] && break
    sleep 1
done
[[ $state == idle ]] || die "node not idle after 60 s (state '$state'): /var/log/slurm/"
timeout 60 srun -N1 -n1 true || die "test job failed"
T_UP=$(echo "$(date +%s.%N) - $t0" | bc)
say "cluster up in ${T_UP%.*} s ($N_PKGS packages; node localhost, $NCPU CPUs, $MEM MB)"

# --- 3. the SLURM run ----------------------------------------------------------------
say "SLURM run: snakemake --profile profiles/slurm ${TARGETS[*]} (tiny) in $WORK/slurm"
t0=$(date +%s.%N)
timeout -s INT "$TIMEOUT" "${SNAKE[@]}" --directory "$WORK/slurm" --profile "$REPO/profiles/slurm" \
    --slurm-status-command squeue --verbose "${EXTRA[@]}" -- "${TARGETS[@]}" >"$WORK/slurm.log" 2>&1 \
    || die "SLURM run failed: $WORK/slurm.log"
T_SLURM=$(echo "$(date +%s.%N) - $t0" | bc)
N_SBATCH=$(grep -c 'sbatch call: ' "$WORK/slurm.log" || true)
N_LOCALRULE=$(grep -c '^\s*localrule ' "$WORK/slurm.log" || true)
say "jobs run on this (login) node, by rule:"
grep -o '^\s*localrule [a-z_0-9]*' "$WORK/slurm.log" | awk '{print $2}' | sort | uniq -c
say "sbatch calls, by rule or group (the --comment):"
grep -o "sbatch call: .*" "$WORK/slurm.log" | sed -n "s/.*--comment '\?\([^' ]*\).*/\1/p" \
    | sed 's/_wildcards.*//; s/^rule_[0-9a-f-]\{36\}$/group (run + spectrum)/' | sort | uniq -c
say "sbatch calls, by CPUs asked:"
grep -o 'sbatch call: .*' "$WORK/slurm.log" | grep -o -- '--cpus-per-task=[0-9]*' | sort | uniq -c
say "--cores given to the job steps (their exec lines):"
grep -o "sbatch call: .*" "$WORK/slurm.log" | grep -o -- "--cores '\?[a-z0-9]*" | sort | uniq -c
say "job-step srun lines (SLURM job logs):"
find "$WORK/slurm/.snakemake/slurm_logs" -name '*.log' -exec cat {} + 2>/dev/null \
    | grep -o 'srun -n1 [^ ]* *--cpus-per-task=[0-9]*' | sort | uniq -c || true
N_FAILED=$(grep -c 'Error in rule\|Error in group' "$WORK/slurm.log" || true)

# --- 4. nothing left to do; the data -------------------------------------------------
DRY=$(cd "$WORK/slurm" && "${SNAKE[@]}" --directory "$WORK/slurm" --profile "$REPO/profiles/slurm" \
      --slurm-status-command squeue "${EXTRA[@]}" -n -- "${TARGETS[@]}" 2>&1 || true)
if grep -q 'Nothing to be done' <<<"$DRY"; then NOTHING=yes; else NOTHING=no; fi
echo "$DRY" > "$WORK/dry-run.log"
say "comparing every output with the local run"
if python "$REPO/benchmarks/compare_outputs.py" "$LOCAL" "$WORK/slurm" | tee "$WORK/compare.txt"; then
    SAME=yes
else
    SAME=no
fi

printf '\n%-44s %s\n' "jobs of the local run" "$N_LOCAL"
printf '%-44s %s\n' "SLURM jobs (sbatch calls)" "$N_SBATCH"
printf '%-44s %s\n' "jobs run locally in the SLURM run (localrule)" "$N_LOCALRULE"
printf '%-44s %s\n' "failed jobs (retried) in the SLURM run" "$N_FAILED"
printf '%-44s %s s\n' "wall, local -j$(nproc)" "${T_LOCAL%.*}"
if [[ $T_LOCAL == nan ]]; then
    printf '%-44s %.0f s\n' "wall, --profile profiles/slurm" "$T_SLURM"
else
    printf '%-44s %.0f s (%.1fx local)\n' "wall, --profile profiles/slurm" "$T_SLURM" \
        "$(echo "$T_SLURM / $T_LOCAL" | bc -l)"
fi
printf '%-44s %.0f s\n' "cluster up (install, configure, test job)" "$T_UP"
printf '%-44s %s\n' "every output identical to the local run" "$SAME"
printf '%-44s %s\n' "dry run afterwards plans nothing" "$NOTHING"
[[ $SAME == yes && $NOTHING == yes ]]
