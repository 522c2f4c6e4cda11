#!/usr/bin/env bash
# Installs the build tree BUILD into a fresh prefix, checks what lands there, and builds a lab's
# own program (tests/install/consumer/) against it twice: with CMake (find_package(mmc)) and
# with pkg-config. Both must print what mmc's planner and LCM types give; the installed mmc must
# run, also a command that mmc-camera runs.
# Usage: install_test.sh BUILD SOURCE
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }
for f in bin/mmc bin/mmc-camera bin/mmcd include/mmc/core/polyomino.hpp include/mmc/planner/tcsa_graph.hpp \
         include/mmc/mmc/plan_t.hpp share/mmc/lcm_types/plan_t.lcm share/mmc/python/mmc/__init__.py \
         share/mmc/python/mmc_lcm_log.py share/mmc/examples/targets/plus.json; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
config=$(find "$prefix" -name mmcConfig.cmake)
pc=$(find "$prefix" -name mmc.pc)
[ -n "$config" ] && [ -n "$pc" ] || fail "no mmcConfig.cmake or mmc.pc under $prefix"

expected="plus: 2736 nodes, 17200 edges; heartbeat:"
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "find_package(mmc) failed"; }
cmake --build "$work/consumer" > "$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the CMake consumer did not build"; }
out=$("$work/consumer/consumer")
[[ $out == "$expected"* ]] || fail "the CMake consumer printed \"$out\""

PKG_CONFIG_PATH=$(dirname "$pc") c++ -O1 "$source/tests/install/consumer/main.cpp" -o "$work/consumer_pc" \
  $(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs mmc) || fail "the pkg-config consumer did not build"
out=$("$work/consumer_pc")
[[ $out == "$expected"* ]] || fail "the pkg-config consumer printed \"$out\""

"$prefix/bin/mmc" --version | grep -q "^mmc 0\." || fail "the installed mmc --version"
"$prefix/bin/mmc" vision --help | grep -q -- "--config" || fail "the installed mmc could not run mmc-camera"
echo "install test: $out"
