#!/usr/bin/env bash
# Sweep throughput (cases per second) of a 64-case plate `modes` grid, two ways
# in one run:
#   pool       `platebif sweep`: every case in one process on a pool of JOBS threads;
#   processes  64 separate `platebif modes --json` processes, JOBS at a time (xargs -P),
#              each case's JSON written to a file, as a shell loop over cases would.
# The grid: plate.c = log:0.25:4:16 crossed with plate.nu = 0, 0.15, 0.3, 0.45, a
# translation scene at p = 2, with the fixed discretization RITZ (default 16 x 10
# Legendre, n = 160: about 0.05 s of CPU per case). Both routes' first critical loads
# are checked to agree before a number is printed. Repeats REPEATS times (default 3),
# alternating the routes, and prints a Markdown table: the fastest wall time of each
# route, its cases per second and the CPU it used (user + sys over wall: 2.0 = both
# cores busy throughout).
#
# Usage: bench/sweep_throughput.sh        (about 30 s on an idle 2-core machine)
# Environment:
#   PLATEBIF  the executable (default: <repo>/build/platebif)
#   JOBS      threads of the pool and processes at once (default: nproc)
#   REPEATS   runs of each route (default 3)
#   RITZ      the discretization options of every case (default "--ritz.nx 16 --ritz.ny 10");
#             RITZ="" lets every case choose its basis to the default tolerance 1e-8 (slow)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
PLATEBIF=${PLATEBIF:-$repo/build/platebif}
JOBS=${JOBS:-$(nproc)}
REPEATS=${REPEATS:-3}
RITZ=${RITZ---ritz.nx 16 --ritz.ny 10}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '[scene]\nkind = translation\n[motion]\np = 2\n' >"$work/plate.ini"
vary=(--vary plate.c=log:0.25:4:16 --vary plate.nu=0,0.15,0.3,0.45)
# shellcheck disable=SC2086
"$PLATEBIF" sweep --scene "$work/plate.ini" "${vary[@]}" --emit "$work/grid" --quiet -- $RITZ
# "K plate.c=V plate.nu=W" -> "K V W"
sed 's/plate\.c=//; s/plate\.nu=//' "$work/grid/cases.txt" >"$work/cases"

# Runs "$@" and prints "wall cpu" in seconds.
timed() {
  /usr/bin/time -f '%e %U %S' -o "$work/time" "$@" >/dev/null
  awk '{ printf "%s %.3f\n", $1, $2 + $3 }' "$work/time"
}

run_pool() {
  rm -rf "$work/pool"
  # shellcheck disable=SC2086
  timed "$PLATEBIF" sweep --scene "$work/plate.ini" "${vary[@]}" --out "$work/pool" --jobs "$JOBS" --quiet -- $RITZ
}

run_processes() {
  rm -rf "$work/proc" && mkdir "$work/proc"
  export PLATEBIF RITZ work
  # shellcheck disable=SC2016
  timed xargs -P "$JOBS" -L 1 sh -c \
    '"$PLATEBIF" modes --scene "$work/plate.ini" --plate.c "$1" --plate.nu "$2" $RITZ --json >"$work/proc/$0.json"' \
    <"$work/cases"
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
best_pool="" best_proc=""
for _ in $(seq "$REPEATS"); do
  p=$(run_pool) && q=$(run_processes)
  best_pool=$(printf '%s\n%s\n' "$best_pool" "$p" | awk 'NF' | sort -n | head -1)
  best_proc=$(printf '%s\n%s\n' "$best_proc" "$q" | awk 'NF' | sort -n | head -1)
done

python3 - "$work" <<'PY'
import json, pathlib, sys
work = pathlib.Path(sys.argv[1])
rows = [json.loads(line) for line in (work / "pool" / "sweep.jsonl").read_text().splitlines()]
assert len(rows) == 64 and all(r["status"] == "ok" for r in rows), "the pool's sweep has failed cases"
for r in rows:
    alone = json.loads((work / "proc" / ("%02d.json" % r["case"])).read_text())
    a, b = r["critical_loads.1.lambda"], alone["critical_loads"][0]["lambda"]
    assert a == b, "case %d: pool %r, process %r" % (r["case"], a, b)
PY

cases=64
echo "| route (JOBS = $JOBS, ${RITZ:-default tolerance}) | cases | wall [s] | cases / s | CPU / wall |"
echo "|---|---|---|---|---|"
for route in pool processes; do
  line=$([ "$route" = pool ] && echo "$best_pool" || echo "$best_proc")
  read -r wall cpu <<<"$line"
  awk -v r="$route" -v n="$cases" -v w="$wall" -v c="$cpu" \
    'BEGIN { printf "| %s | %d | %.2f | %.3g | %.2f |\n", r == "pool" ? "platebif sweep, one process, thread pool" : "64 platebif modes processes (xargs -P)", n, w, n / w, c / w }'
done
echo
echo "(fastest of $REPEATS runs each, alternating; load average (1, 5, 15 min) before the runs: $load_before)"
