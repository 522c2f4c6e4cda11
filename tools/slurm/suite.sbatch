#!/usr/bin/env bash
#SBATCH --job-name=mmc-suite
#SBATCH --cpus-per-task=1
#SBATCH --output=mmc-suite-%A_%a.out
# One task of a job array: its shard of an experiment suite. mmc experiment takes the shard from
# SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT, and MMC_OUT must hold "{shard}" so that every
# task writes a file of its own. A task that is killed and submitted again (same array index)
# resumes its file: the instances already there are kept, an incomplete last line is planned again.
#
#   MMC_OUT='results/size{shard}.jsonl' sbatch --array=0-15 tools/slurm/suite.sbatch --suite size --samples 30
#
# MMC is the mmc binary (default: mmc on PATH); the arguments are those of mmc experiment.
set -euo pipefail
: "${MMC_OUT:?set MMC_OUT to the results path, with {shard} in it}"
case "$MMC_OUT" in *"{shard}"*) ;; *) echo "MMC_OUT must contain {shard}: $MMC_OUT" >&2; exit 2 ;; esac
exec "${MMC:-mmc}" experiment "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$MMC_OUT"
