#!/usr/bin/env bash
# Clean-build time of the test command's targets (scripts/run_tests.sh builds
# `platebif_tests`: the layers, the executable, the test binaries and the Python
# module), with and without precompiled headers (PLATEBIF_PCH,
# cmake/PlatebifLayers.cmake), in one run: each configuration is built from an
# empty build directory, without a compiler cache, ROUNDS times alternately.
# Prints wall and CPU (user + system) seconds per build and the ratios.
#   bash bench/build_time.sh [ROUNDS]       # default 1; writes /tmp/platebif-build-time-*
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-1}
jobs=$(nproc)
base=$(mktemp -d /tmp/platebif-build-time-XXXXXX)
trap 'rm -rf "$base"' EXIT
build_once() {  # build_once ON|OFF -> "wall cpu"
  local dir="$base/pch-$1"
  rm -rf "$dir"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DPLATEBIF_PCH="$1" >/dev/null
  local times TIMEFORMAT='%R %U %S'  # bash's time: wall, then the children's user and system CPU
  times=$( { time cmake --build "$dir" -j"$jobs" --target platebif_tests >/dev/null 2>&1; } 2>&1)
  rm -rf "$dir"
  awk '{printf "%.0f %.0f\n", $1, $2 + $3}' <<<"$times"
}
printf '%-8s %-6s %9s %9s\n' round pch wall_s cpu_s
declare -A wall cpu
for round in $(seq "$rounds"); do
  for pch in OFF ON; do
    read -r w c < <(build_once "$pch")
    printf '%-8s %-6s %9s %9s\n' "$round" "$pch" "$w" "$c"
    wall[$pch]=$(( ${wall[$pch]:-0} + w ))
    cpu[$pch]=$(( ${cpu[$pch]:-0} + c ))
  done
done
awk -v wo="${wall[OFF]}" -v wn="${wall[ON]}" -v co="${cpu[OFF]}" -v cn="${cpu[ON]}" -v j="$jobs" 'BEGIN {
  printf "without / with precompiled headers: wall %.2fx, CPU %.2fx (%d jobs)\n", wo / wn, co / cn, j }'
