#!/usr/bin/env bash
# clang-tidy (.clang-tidy: bug-prone constructs and needless copies) over every
# C++ source of the project that the build compiles: the layers, the tests, the
# benchmarks and the fuzzers, each with its flags from BUILD/compile_commands.json
# (the top CMakeLists.txt exports it on every configure).
# Parallel over JOBS processes (default: every core); exit 1 on any finding
# (.clang-tidy makes every warning an error), naming the files.
#   scripts/run_tidy.sh [BUILD [REGEX]]   BUILD defaults to build; REGEX (grep -E)
#                                         keeps only the paths it matches
#   JOBS=2 scripts/run_tidy.sh build '^(io|core|continuation)/'

set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
filter=${2:-}
database="$build/compile_commands.json"
if [ ! -f "$database" ]; then
  echo "run_tidy.sh: no $database; configure and build it first (scripts/build.sh)" >&2
  exit 2
fi
jobs=${JOBS:-$(nproc)}
# The tracked sources the database compiles (a file outside it has no flags to
# check it with: say so rather than skip it silently).
mapfile -t tracked < <(git ls-files '*.cc' | grep -E "${filter:-.}")
mapfile -t compiled < <(python3 -c 'import json, os, sys
for entry in json.load(open(sys.argv[1])):
    print(os.path.relpath(os.path.join(entry["directory"], entry["file"])))' "$database" | sort -u)
declare -A in_database
for f in "${compiled[@]}"; do in_database["$f"]=1; done
units=()
missing=()
for f in "${tracked[@]}"; do
  if [ -n "${in_database[$f]:-}" ]; then units+=("$f"); else missing+=("$f"); fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "run_tidy.sh: not in $database (not built by this configuration), not checked:" >&2
  printf '  %s\n' "${missing[@]}" >&2
fi
log=${TIDY_LOG:-$(mktemp)}
# The database without the precompiled header (cmake/PlatebifLayers.cmake,
# PLATEBIF_PCH): clang cannot read GCC's, and each file is checked with the
# includes it names itself.
database_dir=$(mktemp -d)
if [ -n "${TIDY_LOG:-}" ]; then
  trap 'rm -rf "$database_dir"' EXIT
else
  trap 'rm -rf "$log" "$database_dir"' EXIT
fi
python3 -c 'import json, shlex, sys
entries = json.load(open(sys.argv[1]))
for entry in entries:
    words = shlex.split(entry.pop("command")) if "command" in entry else entry.pop("arguments")
    kept = []
    for word in words:
        if kept and kept[-1] == "-include" and word.endswith("cmake_pch.hxx"):
            kept.pop()
        elif word not in ("-Winvalid-pch", "-Werror=invalid-pch"):
            kept.append(word)
    entry["arguments"] = kept
json.dump(entries, open(sys.argv[2], "w"), indent=1)' "$database" "$database_dir/compile_commands.json"
start=$(date +%s)
# GCC's warning flags that clang does not know are not findings.
status=0
printf '%s\n' "${units[@]}" |
  xargs -P "$jobs" -n 1 clang-tidy -p "$database_dir" --quiet --extra-arg=-Wno-unknown-warning-option \
    --extra-arg=-Wno-ignored-optimization-argument --extra-arg=-Wno-unused-command-line-argument >"$log" 2>&1 ||
  status=$?
seconds=$(($(date +%s) - start))
if [ "$status" -ne 0 ]; then
  grep -E '(warning|error):' "$log" | sort -u >&2 || cat "$log" >&2
  echo "run_tidy.sh: findings in ${#units[@]} translation units (${seconds} s, $jobs jobs)" >&2
  exit 1
fi
echo "run_tidy.sh: ${#units[@]} translation units clean (${seconds} s, $jobs jobs)"
