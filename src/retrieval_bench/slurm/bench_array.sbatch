#!/usr/bin/env bash
# A Slurm array of benchmark shards: task i of n runs `bench.sh --shard i/n` into OUT/shard_i; merge
# afterwards with `launch_scripts/bench.sh merge --out OUT/merged OUT/shard_*`.
#   RETRIEVAL_ROOT=/path/to/repo sbatch --array=0-3 bench_array.sbatch OUT [bench options...]
# Every task needs the built workspace at RETRIEVAL_ROOT (a shared file system on a real cluster).
#SBATCH --job-name=retrieval_bench
#SBATCH --cpus-per-task=1
#SBATCH --output=retrieval_bench_%A_%a.log
set -euo pipefail
root="${RETRIEVAL_ROOT:?set RETRIEVAL_ROOT to the repository (the built workspace)}"
out="${1:?usage: sbatch --array=0-(n-1) bench_array.sbatch OUT [bench options...]}"
shift
i="${SLURM_ARRAY_TASK_ID:?not a Slurm array task}"
n="${SLURM_ARRAY_TASK_COUNT:?not a Slurm array task}"
exec "$root/launch_scripts/bench.sh" --shard "$i/$n" --out "$out/shard_$i" "$@"
