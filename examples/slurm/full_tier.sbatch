#!/usr/bin/env bash
# One task of the full tier's job array: shard $SLURM_ARRAY_TASK_ID of $SHARDS.
#
#   sbatch --array=1-32 --export=ALL,SHARDS=32 examples/slurm/full_tier.sbatch
#
# Each task deals the runs with `restitution run --shard I/N` (the same partition in every task:
# it is computed from the run times recorded in results/), computes its shard's runs into
# shards/<I>, and exits 0 when they complete, whatever their verdicts. The merge job
# (merge.sbatch) folds the shards into results/ and writes REPORT.md.
#SBATCH --job-name=restitution-shard
#SBATCH --cpus-per-task=1
#SBATCH --output=shards/logs/%A_%a.out
set -euo pipefail
: "${SHARDS:?set SHARDS to the array size}"
: "${FIDELITY:=full}"
: "${CASES:=all}"
BIN="${RESTITUTION:-target/release/restitution}"
I="${SLURM_ARRAY_TASK_ID:?run as a job array}"
THREADS="${SLURM_CPUS_PER_TASK:-1}"
mkdir -p "shards/$I"
# shellcheck disable=SC2086
exec "$BIN" run $CASES "--$FIDELITY" --shard "$I/$SHARDS" --threads "$THREADS" \
    --cache "shards/$I" --costs results
