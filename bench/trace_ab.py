#!/usr/bin/env python3
"""Two platebif executables on the shipped panel's traces, interleaved (A, B, A, B, ...): wall, CPU, peak memory.

    python3 bench/trace_ab.py A/platebif B/platebif [--repeat 1] [--sizes 16 24] [--default]

Used for the quartic's sum factorization (core/ritz/sum_factorized_gram.h): A built from the commit
before it, B from the commit with it. Each command is `trace --scene scenes/paper_translation.ini
--ritz.basis enriched --ritz.nx N --ritz.ny N` (and, with --default, the scene's own choice of the
discretization), into a scratch directory. Prints, per command and executable, the fastest wall and
CPU (user + system of the child) time over the repeats and its peak resident memory, then B / A of the
fastest wall and CPU times.
"""

import argparse
import os
import pathlib
import subprocess
import tempfile
import time

REPOSITORY = pathlib.Path(__file__).resolve().parents[1]
SCENE = REPOSITORY / "scenes" / "paper_translation.ini"


def commands(sizes, with_default):
    listed = [(f"trace, enriched {n} x {n}", ["--ritz.basis", "enriched", "--ritz.nx", str(n), "--ritz.ny", str(n)])
              for n in sizes]
    if with_default:
        listed.append(("trace, default discretization", []))
    return listed


def run(arguments):
    """Wall [s], CPU [s], peak resident memory [MB] of one child."""
    start = time.monotonic()
    child = subprocess.Popen(arguments, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.monotonic() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(arguments)} exited with {os.waitstatus_to_exitcode(status)}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--sizes", type=int, nargs="*", default=[16, 24])
    parser.add_argument("--default", action="store_true", help="also the trace with no ritz options")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        print("| command | A wall [s] | A CPU [s] | A peak [MB] | B wall [s] | B CPU [s] | B peak [MB] "
              "| B / A wall | B / A CPU |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for name, ritz in commands(options.sizes, options.default):
            results = {options.a: [], options.b: []}
            for _ in range(options.repeat):
                for executable in (options.a, options.b):
                    out = pathlib.Path(scratch) / "trace"
                    results[executable].append(
                        run([executable, "trace", "--scene", str(SCENE), "--quiet", "--out", str(out), "--force"] +
                            ritz))
            a, b = results[options.a], results[options.b]
            a_wall, a_cpu, a_peak = min(r[0] for r in a), min(r[1] for r in a), max(r[2] for r in a)
            b_wall, b_cpu, b_peak = min(r[0] for r in b), min(r[1] for r in b), max(r[2] for r in b)
            print(f"| {name} | {a_wall:.1f} | {a_cpu:.1f} | {a_peak:.0f} | {b_wall:.1f} | {b_cpu:.1f} | {b_peak:.0f} "
                  f"| {b_wall / a_wall:.3f} | {b_cpu / a_cpu:.3f} |", flush=True)


if __name__ == "__main__":
    main()
