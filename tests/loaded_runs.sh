#!/usr/bin/env bash
# Runs the multi-process test suites (every test that starts nodes in a private network
# namespace) N times (default 10) with stress-ng keeping every core busy beside them, and prints
# one line per run. Not part of the test command: it shows that no multi-process test depends on
# timing or load. Needs a built build/ (tools/bootstrap.sh build); installs stress-ng if missing.
#
#   tests/loaded_runs.sh [N]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${1:-10}
if ! command -v stress-ng > /dev/null; then
  sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends stress-ng > /dev/null
fi
suites='^(CalibrateCameraCommand|CoilNode|HilRun|HostileBus|LcmLog|LcmMultiProcess|Mmcd|SimNode|VisionCommand|VisionNode)\.'
out=$(mktemp -d)
failed=0
for k in $(seq 1 "$runs"); do
  stress-ng --cpu "$(nproc)" --cpu-load 100 --timeout 0 > /dev/null 2>&1 &
  load=$!
  began=$(date +%s)
  rc=0
  ctest --test-dir "$root/build" -R "$suites" -j "$(nproc)" --timeout 600 --output-on-failure > "$out/run_$k.log" 2>&1 || rc=$?
  kill "$load"
  wait "$load" 2> /dev/null || true
  echo "run $k of $runs: $(grep -E 'tests passed' "$out/run_$k.log") ($(( $(date +%s) - began )) s wall)"
  [ "$rc" -eq 0 ] || { failed=$((failed + 1)); grep -E '\(Failed\)|\(Timeout\)' "$out/run_$k.log" || true; }
done
echo "$((runs - failed)) of $runs loaded runs green; logs in $out"
[ "$failed" -eq 0 ]
