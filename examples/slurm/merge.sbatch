#!/usr/bin/env bash
# After every shard of the array: fold shards/* into results/ and write REPORT.md.
#
#   sbatch --dependency=afterok:<array job id> examples/slurm/merge.sbatch
#SBATCH --job-name=restitution-merge
#SBATCH --cpus-per-task=2
#SBATCH --output=shards/logs/merge_%j.out
set -euo pipefail
: "${FIDELITY:=full}"
BIN="${RESTITUTION:-target/release/restitution}"
"$BIN" cache merge shards/[0-9]* --into results
exec "$BIN" report "--$FIDELITY" --threads "${SLURM_CPUS_PER_TASK:-2}"
