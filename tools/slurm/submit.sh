#!/usr/bin/env bash
# Submits a suite as a SLURM job array and its report as a job that runs once every task has
# succeeded. Prints the two job ids.
#
#   tools/slurm/submit.sh TASKS RESULTS_DIR -- mmc experiment arguments (--suite size --samples 30 ...)
#
# Results go to RESULTS_DIR/SUITE.shard-I-of-TASKS.jsonl, merged into RESULTS_DIR/SUITE.jsonl,
# with the report in RESULTS_DIR/report/. A task that fails or is killed leaves the report job
# pending (its dependency can no longer be met): cancel it, submit the task again as its shard,
#   MMC_OUT='RESULTS_DIR/SUITE{shard}.jsonl' sbatch tools/slurm/suite.sbatch ARGS... --shard I/TASKS
# (it resumes its file), and tools/slurm/report.sbatch after it with --dependency=afterok:JOB.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
[ $# -ge 3 ] && [ "$3" = -- ] || { echo "usage: $0 TASKS RESULTS_DIR -- EXPERIMENT_ARGS..." >&2; exit 2; }
tasks=$1
dir=$2
shift 3
suite=""
args=("$@")
for ((i = 0; i < ${#args[@]}; ++i)); do [ "${args[i]}" = --suite ] && suite=${args[i + 1]:-}; done
[ -n "$suite" ] || { echo "the experiment arguments need --suite" >&2; exit 2; }
[ "$tasks" -ge 1 ] 2>/dev/null || { echo "TASKS must be a positive number: $tasks" >&2; exit 2; }
mkdir -p "$dir"
array=$(MMC_OUT="$dir/$suite{shard}.jsonl" sbatch --parsable --array=0-$((tasks - 1)) --chdir="$dir" \
        "$here/suite.sbatch" "$@")
report=$(sbatch --parsable --dependency=afterok:"$array" --chdir="$dir" \
         "$here/report.sbatch" "$dir/$suite.jsonl" "$dir/$suite.shard-*-of-$tasks.jsonl" "$dir/report")
echo "array $array report $report"
