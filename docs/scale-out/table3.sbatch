#!/bin/bash
# table3.sbatch: mkdir -p logs && sbatch --array=0-49 table3.sbatch
#SBATCH --job-name=table3
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=logs/table3-%a.log
set -euo pipefail
cd "$SLURM_SUBMIT_DIR"        # the repository, on a shared file system
REFLEX_NAV=${REFLEX_NAV:-target/release/reflex-nav}
RUNS=${RUNS:-1000}
SETTINGS=${SETTINGS:-config/experiments.yaml}
SHARDS=${SHARDS:-50}          # the array's size: fixed, also when one task is rerun
OUT=${OUT:-results/table3-parts}
"$REFLEX_NAV" experiment table3 --runs "$RUNS" --seed 1 --settings "$SETTINGS" \
  --threads "$SLURM_CPUS_PER_TASK" \
  --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --out "$OUT"
