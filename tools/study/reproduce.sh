#!/usr/bin/env bash
# Re-creates every table and figure of docs/study.md from the committed results files:
#
#   tools/study/reproduce.sh [BUILD_DIR]      # default build/
#
# writes docs/study/study.md (tables, answer) and its forest plots (SVG, and PNG when
# rsvg-convert from librsvg2-bin is installed), and docs/study/report/ (mmc report: per-suite
# charts of success with Wilson intervals, planning time and cost, with n under every bar, as
# PNG and SVG), and docs/study/hil/ (mmc report of the closed-loop runs in results/hil/).
# Nothing is planned or run again: the analysis reads results/ only, and is deterministic.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
mmc=${1:-$root/build}/tools/mmc
[ -x "$mmc" ] || { echo "no mmc at $mmc: build first (tools/bootstrap.sh build)" >&2; exit 1; }
mmc=$(realpath "$mmc")
# Paths relative to the checkout, so that the pages name the files the same on every machine.
cd "$root"
out=docs/study
results=(results/*.jsonl)
"$mmc" report "${results[@]}" --out "$out/report"
"$mmc" study "${results[@]}" --out "$out"
"$mmc" report results/hil/*.jsonl --out "$out/hil"
if command -v rsvg-convert >/dev/null; then
  for svg in "$out"/*.svg; do rsvg-convert --background-color=white -o "${svg%.svg}.png" "$svg"; done
else
  echo "note: rsvg-convert (librsvg2-bin) is not installed; the effect plots are SVG only" >&2
fi
