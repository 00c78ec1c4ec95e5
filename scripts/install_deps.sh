#!/usr/bin/env bash
# Installs every Debian package platebif needs to build, test and plot.
# Skips apt entirely when everything is already present, so repeated runs are fast.
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev libsundials-dev
          libboost-program-options-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev gnuplot-nox
          clang libclang-rt-14-dev  # clang, libFuzzer: scripts/run_fuzz.sh
          clang-format clang-tidy  # scripts/check_style.sh
          parallel  # the emitted GNU parallel script of platebif sweep (tests/cli/sweep_cli_test.cc)
          python3-vtk9  # VTK's reader checks the shape files (tests/problems/shape_files_test.cc)
          liblapack-dev libspectra-dev  # only bench/library_comparison.cc (platebif_library_bench)
          pybind11-dev python3-dev python3-numpy  # the Python module (python/, docs/python.md)
          python3-pytest python3-matplotlib python3-pandas)  # its tests, the example, DataFrames
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
