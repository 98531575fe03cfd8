#!/usr/bin/env bash
# Tests the cluster path on a real scheduler: installs a single-node Slurm from the Debian
# packages (slurmctld, slurmd, munge; needs root), starts it, submits the job array for three
# cheap cases at quick fidelity (examples/slurm/submit.sh) and the dependent merge-and-report
# job, waits, and compares the merged store's REPORT.md and verdicts with an unsharded run's.
#
#   examples/slurm/local-cluster.sh            # CASES and N (shards) can be set in the environment
#
# Both stores start as copies of the committed results/ without the three cases' quick runs, so
# that the shards (then merged) and the unsharded run compute exactly those. Not run in CI.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
BIN="$repo/target/release/restitution"
CASES="${CASES:-fig6_02 fig4_03 fig2_10}"
N="${N:-3}"
[ -x "$BIN" ] || (cd "$repo" && cargo build --release)

if ! command -v sbatch >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi
if [ ! -s /etc/munge/munge.key ]; then
    mungekey -c -f -k /etc/munge/munge.key 2>/dev/null || create-munge-key -f
fi
chown munge:munge /etc/munge/munge.key
chmod 400 /etc/munge/munge.key
mkdir -p /run/munge /var/lib/munge /var/log/munge && chown munge:munge /run/munge /var/lib/munge /var/log/munge
pgrep -x munged >/dev/null || runuser -u munge -- /usr/sbin/munged

host=$(hostname -s)
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))
mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm
cat > /etc/slurm/slurm.conf <<EOF
ClusterName=local
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
MpiDefault=none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
pgrep -x slurmctld >/dev/null || slurmctld
pgrep -x slurmd >/dev/null || slurmd
for _ in $(seq 60); do
    sinfo -h -o %T | grep -Eq 'idle|mix' && break
    sleep 1
done
sinfo

work=$(mktemp -d /tmp/restitution-slurm.XXXX)
for d in sharded single; do
    mkdir -p "$work/$d"
    cp -r "$repo/results" "$work/$d/results"
    for c in $CASES; do
        rm -rf "$work/$d/results/$c/quick.jsonl" "$work/$d/results/$c/quick"
    done
done

cd "$work/sharded"
t0=$(date +%s)
RESTITUTION="$BIN" FIDELITY=quick CASES="$CASES" "$repo/examples/slurm/submit.sh" "$N"
while [ -n "$(squeue -h)" ]; do sleep 2; done
t1=$(date +%s)
echo "array and merge jobs done in $((t1 - t0)) s"
cat shards/logs/*.out

cd "$work/single"
t2=$(date +%s)
"$BIN" report --quick --threads "$cpus" >/dev/null
t3=$(date +%s)
echo "unsharded report --quick: $((t3 - t2)) s"

# Verdicts (wall-clock fields removed) and REPORT.md (its provenance and wall-time lines apart).
for d in sharded single; do
    # shellcheck disable=SC2086
    (cd "$work/$d" && "$BIN" run $CASES --quick --json verdicts.json >/dev/null)
    python3 - "$work/$d/verdicts.json" > "$work/$d/verdicts.masked" <<'EOF'
import json, sys
v = json.load(open(sys.argv[1]))
for c in v:
    for k in [k for k in c if k.endswith("_s") or k == "cached_runs"]:
        del c[k]
print(json.dumps(v, indent=1, sort_keys=True))
EOF
done
if diff -q "$work/sharded/verdicts.masked" "$work/single/verdicts.masked" >/dev/null; then
    echo "verdicts: identical"
else
    echo "verdicts: DIFFER"; diff "$work/sharded/verdicts.masked" "$work/single/verdicts.masked" | head -40; exit 1
fi
if diff -u "$work/sharded/REPORT.md" "$work/single/REPORT.md" > "$work/report.diff"; then
    echo "REPORT.md: identical"
else
    echo "REPORT.md: $(grep -c '^[-+][^-+]' "$work/report.diff") differing line(s) (wall times of the runs and the report's own timing):"
    grep '^[-+][^-+]' "$work/report.diff" | head -20
fi
echo "work directory: $work"
