#!/usr/bin/env bash
# A suite run as a SLURM job array on a real single-node cluster (tools/slurm/local_cluster.sh):
# four tasks, one of them killed halfway and submitted again, then the report job. The merged
# results must hold exactly the records of a single-machine run of the same instances (all but
# the measured times), and the killed task's first records must have been kept, not planned again.
#
#   tests/slurm/job_array_test.sh MMC_BINARY SOURCE_DIR
#
# Exit 77 (skipped) without root: the SLURM daemons need it. Runs in a network namespace of its
# own, so that the cluster's ports are on a private loopback.
set -euo pipefail

mmc=$1
src=$2
if [ "$(id -u)" -ne 0 ]; then
  echo "skipped: the SLURM daemons need root"
  exit 77
fi
if [ -z "${MMC_IN_PRIVATE_NETWORK:-}" ]; then
  exec env MMC_IN_PRIVATE_NETWORK=1 unshare -n "$0" "$@"
fi
ip link set lo up
# getaddrinfo with AI_ADDRCONFIG, as SLURM calls it, finds nothing to bind to while loopback is
# the only interface with an address; a second address on lo (never routed anywhere) fixes that.
ip addr add 10.254.0.1/32 dev lo

work=$(mktemp -d)
cluster=$work/cluster
cleanup() {
  "$src/tools/slurm/local_cluster.sh" stop "$cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$cluster"/log/*.log "$work"/res/*.out; do [ -f "$f" ] && { echo "== $f" >&2; tail -n 20 "$f" >&2; }; done
  exit 1
}
# Waits (polling, up to 10 minutes as a guard, never as a delay) until the command succeeds.
wait_for() {
  for _ in $(seq 6000); do "$@" && return 0; sleep 0.1; done
  fail "gave up waiting for: $*"
}

eval "$("$src/tools/slurm/local_cluster.sh" start "$cluster")"
export SLURM_CONF

experiment=(--suite size --points n=5,n=6 --samples 2 --timeout 60)
res=$work/res
killed=$res/size.shard-2-of-4.jsonl
# Task 2 runs mmc through this wrapper the first time: once its first record is written, mmc
# is stopped, so that the task is surely killed in the middle of its shard.
cat > "$work/mmc" <<WRAPPER
#!/usr/bin/env bash
if [ "\${SLURM_ARRAY_TASK_ID:-}" = 2 ]; then
  "$mmc" "\$@" &
  pid=\$!
  while kill -0 \$pid 2>/dev/null && [ "\$(wc -l < "$killed" 2>/dev/null || echo 0)" -lt 1 ]; do sleep 0.02; done
  kill -STOP \$pid 2>/dev/null || true
  touch "$work/stopped"
  wait \$pid
else
  exec "$mmc" "\$@"
fi
WRAPPER
chmod +x "$work/mmc"
export MMC=$work/mmc

read -r _ array _ report < <("$src/tools/slurm/submit.sh" 4 "$res" -- "${experiment[@]}")
echo "array job $array, report job $report"
wait_for test -e "$work/stopped"
lines=$(wc -l < "$killed")
share=3  # 2 points × 2 samples × 3 strategies over 4 tasks
[ "$lines" -ge 1 ] && [ "$lines" -lt "$share" ] || fail "task 2 had $lines of its $share records when stopped"
scancel --signal=KILL "${array}_2"
array_done() { [ -z "$(squeue -h -j "$array" -o %i 2>/dev/null)" ]; }
wait_for array_done
# The report waits for every task to succeed, which can no longer happen.
[ -n "$(squeue -h -j "$report" -o %i)" ] || fail "the report job ran although task 2 was killed"
scancel "$report"
for task in 0 1 3; do [ "$(wc -l < "$res/size.shard-$task-of-4.jsonl")" -eq "$share" ] || fail "task $task did not finish"; done

# Submitted again as the shard it was (not as a one-task array), task 2 resumes its file.
first=$(head -n 1 "$killed")
export MMC=$mmc
again=$(MMC_OUT="$res/size{shard}.jsonl" sbatch --parsable --chdir="$res" "$src/tools/slurm/suite.sbatch" \
        "${experiment[@]}" --shard 2/4)
report=$(sbatch --parsable --dependency=afterok:"$again" --chdir="$res" "$src/tools/slurm/report.sbatch" \
         "$res/size.jsonl" "$res/size.shard-*-of-4.jsonl" "$res/report")
report_done() { [ -z "$(squeue -h -j "$report" -o %i 2>/dev/null)" ]; }
wait_for report_done
[ "$(head -n 1 "$killed")" = "$first" ] || fail "task 2's first record was planned again"
[ -f "$res/report/report.md" ] && [ -f "$res/report/study/study.md" ] || fail "the report job wrote no report"

"$mmc" experiment "${experiment[@]}" --jobs 2 --out "$work/single.jsonl" > /dev/null
python3 - "$res/size.jsonl" "$work/single.jsonl" <<'PY'
import json, sys
def records(path):
    out = {}
    for line in open(path):
        r = json.loads(line)
        for measured in ("planning_time_s", "planning_cpu_s"):
            r.pop(measured)
        out[r["key"]] = r
    return out
merged, single = records(sys.argv[1]), records(sys.argv[2])
if merged != single:
    sys.exit(f"the merged results differ from the single-machine run: {sorted(set(merged) ^ set(single))} "
             f"or contents of {[k for k in merged if k in single and merged[k] != single[k]]}")
print(f"merged = single-machine run: {len(merged)} records")
PY
echo "PASS"
