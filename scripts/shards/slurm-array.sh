#!/usr/bin/env bash
# A campaign split into 8 shards as a Slurm job array: `sbatch scripts/shards/slurm-array.sh`,
# then `hilbench merge results/all.db results/shard-*.db` once the array has finished.
#SBATCH --job-name=hilbench-sensor-dropouts
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
set -euo pipefail
build/tools/hilbench campaign fault_injection/campaigns/sensor_dropouts.yaml \
  --shard "${SLURM_ARRAY_TASK_ID}/8" --jobs "${SLURM_CPUS_PER_TASK}" --quiet \
  --out results/runs --db "results/shard-${SLURM_ARRAY_TASK_ID}.db"
