#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and builds mmc, then runs the main job or the tests.
#
#   tools/bootstrap.sh main   install what is missing, build mmc and mmcd, run the main job
#   tools/bootstrap.sh test   install what is missing, build, run the whole suite normally
#                             (build/), then again with ASan+UBSan (build-asan/) but for the
#                             closed-loop lab runs and the long searches
#   tools/bootstrap.sh build  install what is missing and build build/ only
# test and build also make .venv/, the Python packages the tools and tests use.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)

packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev nlohmann-json3-dev libfmt-dev libbox2d-dev
  libopencv-dev libapriltag-dev libpng-dev
  liblcm-dev liblcm-bin libglib2.0-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libnlopt-cxx-dev libsodium-dev libvalijson-dev libcpp-httplib-dev
  ffmpeg
  liblcm-java default-jdk-headless python3-venv
  chromium-headless-shell
  slurm-wlm munge librsvg2-bin
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "== installing: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

setup_python() {  # the pinned Python packages (tools/python/requirements.txt) in .venv/
  [ -x "$root/.venv/bin/python" ] || python3 -m venv "$root/.venv"
  "$root/.venv/bin/pip" install -q --disable-pip-version-check -r "$root/tools/python/requirements.txt"
}

build() {  # build DIR [cmake args...] [-- TARGET...]: every target unless some are named
  local dir=$1
  shift
  local args=() targets=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do args+=("$1"); shift; done
  [ $# -gt 0 ] && { shift; targets=(--target "$@"); }
  echo "== building $dir${targets:+ (${*})}"
  cmake -S "$root" -B "$root/$dir" -G Ninja "${args[@]}" >/dev/null
  cmake --build "$root/$dir" -j "$jobs" "${targets[@]}"
}

run_tests() {  # run_tests DIR [ctest args...]
  local dir=$1
  shift
  echo "== testing $dir"
  ctest --test-dir "$root/$dir" -j "$jobs" --output-on-failure --timeout 600 "$@"
}

main_job() {
  local mmc="$root/build/tools/mmc"
  local out="$root/build/main_job"
  rm -rf "$out/lab"
  mkdir -p "$out"
  echo "== main job 1/2: the full lab loop on the simulated table (tools/examples/lab/sim_lab.json)"
  echo "   mmcd runs the sim node, coil driver and vision node in a private network and assembles"
  echo "   an L tetromino from what the camera sees, replanning when the table departs from the plan"
  "$root/build/tools/mmcd" --config "$root/tools/examples/lab/sim_lab.json" \
    --goal "$root/tools/examples/targets/l_tetromino.json" --exit-when-done --timeout 600 \
    --private-network --record "$out/lab" 2> "$out/lab.log" \
    || { echo "mmcd did not assemble the goal; its log: $out/lab.log" >&2; tail -20 "$out/lab.log" >&2; return 1; }
  echo
  "$mmc" log-summary "$out/lab/lab.lcm" --changes 10
  echo
  echo "== main job 2/2: plan the assembly of example targets from random scatters (50 x 50 r_C)"
  for name in l_tetromino square plus; do
    local target="$root/tools/examples/targets/$name.json"
    echo
    "$mmc" describe "$target" | head -3
    "$mmc" plan --target "$target" --random-config 1 --workspace 50x50 --timeout 300 \
      --out "$out/$name.plan.json" --png "$out/$name.png" --video "$out/$name.mp4" --speedup 16 \
      && echo "files: $out/$name.plan.json, $name.png, $name.mp4" \
      || echo "not assembled (see $out/$name.plan.json)"
  done
}

case "${1:-}" in
  main)
    install_missing
    build build -- mmc mmcd  # what the main job runs; the nodes are `mmc` commands
    main_job
    ;;
  test)
    install_missing
    setup_python
    # Without debug information: a third faster to compile, and the tests run the same code.
    build build -DMMC_DEBUG_INFO=OFF
    run_tests build
    build build-asan -DMMC_SANITIZE=ON -DMMC_BUILD_BENCHMARKS=OFF
    # The closed-loop lab runs and the long searches take minutes each under the sanitizers and
    # ran in the normal build; one lab run stays in (Mmcd.AssemblesADominoFromASeededStart).
    run_tests build-asan -LE 'closed_loop|long|slurm'
    ;;
  build)
    install_missing
    setup_python
    build build
    ;;
  *)
    echo "usage: tools/bootstrap.sh main|test|build" >&2
    exit 2
    ;;
esac
