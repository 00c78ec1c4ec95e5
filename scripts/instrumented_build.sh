#!/usr/bin/env bash
# The one instrumented build shared by scripts/run_sanitizers.sh and
# scripts/run_fuzz.sh (one compile of the tree instead of two): clang++,
# AddressSanitizer (+ LeakSanitizer) and UndefinedBehaviorSanitizer on every
# target, libFuzzer coverage on the project's code and the fuzzers of fuzz/,
# into build-sanitize/ (SANITIZE_BUILD_DIR). -O1 keeps the instrumented suite
# within CI's time (-O0 is ~3x slower), and line tables (not full debug
# information) are all a sanitizer's stack trace reads (file:line per frame)
# with less to write and link; the benchmarks are not built. The
# portable build (PLATEBIF_NATIVE=OFF): the release pass of
# scripts/run_tests.sh runs the suite on the native (AVX-512) code paths, so
# this pass covers Eigen's SSE2 ones.
#   scripts/instrumented_build.sh [TARGET...]    # default: everything
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${SANITIZE_BUILD_DIR:-build-sanitize}
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$BUILD_DIR" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DPLATEBIF_SANITIZE=address,undefined -DPLATEBIF_FUZZ=ON \
      -DPLATEBIF_BUILD_BENCH=OFF -DPLATEBIF_NATIVE=OFF -DPLATEBIF_PCH=OFF "${launcher[@]}" >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build "$BUILD_DIR" -j"$(nproc)" --target "$@"
else
  cmake --build "$BUILD_DIR" -j"$(nproc)"
fi
