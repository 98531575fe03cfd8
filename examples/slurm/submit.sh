#!/usr/bin/env bash
# Submits the full tier as a job array of N shards and the dependent merge-and-report job.
#
#   examples/slurm/submit.sh 32            # the full tier, 32 single-core tasks
#   FIDELITY=quick CASES="fig6_02 fig4_03" examples/slurm/submit.sh 2
#
# Run from the repository root, after `cargo build --release`. `restitution plan --full
# --shards N` prints what each task is expected to cost.
set -euo pipefail
N="${1:?usage: submit.sh N}"
here="$(dirname "$0")"
mkdir -p shards/logs
array=$(sbatch --parsable --array="1-$N" --export="ALL,SHARDS=$N" "$here/full_tier.sbatch")
merge=$(sbatch --parsable --dependency="afterok:$array" --export=ALL "$here/merge.sbatch")
echo "array job $array ($N shards), merge job $merge"
