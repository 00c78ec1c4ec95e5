#!/usr/bin/env bash
# Every C and C++ file of the project as clang-format (.clang-format) writes it;
# exit 1 naming the files that are not. With --tidy, also clang-tidy's checks
# (.clang-tidy) over every translation unit of build/: scripts/run_tidy.sh.
#   scripts/check_style.sh [--fix] [--tidy]
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cc' '*.c')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  shift
fi
# One clang-format process checks every file (one per file cost a minute of
# process start-ups on a 2-core machine); its diagnostics name the files
# ("path:line:col: error: code should be clang-formatted").
unformatted=()
if ! report=$(clang-format --dry-run -Werror "${files[@]}" 2>&1); then
  mapfile -t unformatted < <(printf '%s\n' "$report" | grep -oE '^[^:]+:[0-9]+:[0-9]+: error' | cut -d: -f1 | sort -u)
  # A failure without a diagnostic line (clang-format itself failed): say what it said.
  [ ${#unformatted[@]} -gt 0 ] || { printf '%s\n' "$report" >&2; exit 1; }
fi
if [ ${#unformatted[@]} -gt 0 ]; then
  echo "check_style.sh: not as clang-format writes them (scripts/check_style.sh --fix):" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  exit 1
fi
echo "check_style.sh: ${#files[@]} files formatted"
if [ "${1:-}" = "--tidy" ]; then
  bash scripts/run_tidy.sh build
fi
