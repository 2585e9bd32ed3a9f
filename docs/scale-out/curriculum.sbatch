#!/bin/bash
# curriculum.sbatch: mkdir -p logs && sbatch --array=0-9 curriculum.sbatch
#SBATCH --job-name=curriculum
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=logs/curriculum-%a.log
set -euo pipefail
cd "$SLURM_SUBMIT_DIR"
REFLEX_NAV=${REFLEX_NAV:-target/release/reflex-nav}
CURRICULUM=${CURRICULUM:-config/curriculum/general.yaml}
SEEDS=${SEEDS:-1,50}
SHARDS=${SHARDS:-10}
OUT=${OUT:-results/general-seeds}
"$REFLEX_NAV" train --curriculum "$CURRICULUM" --seeds "$SEEDS" \
  --threads "$SLURM_CPUS_PER_TASK" \
  --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --out "$OUT"
