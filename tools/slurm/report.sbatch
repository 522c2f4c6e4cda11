#!/usr/bin/env bash
#SBATCH --job-name=mmc-report
#SBATCH --cpus-per-task=1
#SBATCH --output=mmc-report-%j.out
# The follow-up of a suite's job array: merges its shards into one results file and writes the
# report and the study of it. Submit it with --dependency=afterok:ARRAY_JOB (submit.sh does).
#
#   sbatch --dependency=afterok:1234 tools/slurm/report.sbatch results/size.jsonl 'results/size.shard-*.jsonl' report/
#
# Arguments: the merged file to write, a glob of the shard files (quoted), the report folder.
# mmc report reads the shards first, so a malformed or duplicated line stops the merge.
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: report.sbatch MERGED.jsonl 'SHARD_GLOB' REPORT_DIR" >&2; exit 2; }
merged=$1
report=$3
# shellcheck disable=SC2206  # the glob is meant to expand here
shards=($2)
[ -e "${shards[0]}" ] || { echo "no shard files match $2" >&2; exit 1; }
mmc=${MMC:-mmc}
"$mmc" report "${shards[@]}" --out "$report"
cat "${shards[@]}" > "$merged.part"
mv "$merged.part" "$merged"
"$mmc" study "$merged" --out "$report/study"
