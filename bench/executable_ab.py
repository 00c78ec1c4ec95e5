#!/usr/bin/env python3
"""Two platebif executables on the same commands, interleaved (A, B, A, B, ...): CPU time of each run.

    python3 bench/executable_ab.py A/platebif B/platebif [--repeat 5]

Used for the cost of -fPIC (PLATEBIF_PYTHON compiles every layer position-independent): A built
without it, B with it, from the same commit. Prints the fastest and the median CPU time (user +
system of the child) per command and executable, and B / A of the fastest.
"""

import argparse
import pathlib
import resource
import statistics
import subprocess
import tempfile

REPOSITORY = pathlib.Path(__file__).resolve().parents[1]


def commands(scratch):
    return [
        ("modes, plate c = 0.5, tol 1e-8", ["modes", "--scene.kind", "translation", "--plate.c", "0.5", "--json"]),
        ("trace, scenes/paper_translation.ini", ["trace", "--scene", str(REPOSITORY / "scenes" / "paper_translation.ini"),
                                                 "--quiet", "--out", str(scratch / "trace"), "--force"]),
    ]


def cpu_seconds(arguments):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(arguments, capture_output=True, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--repeat", type=int, default=5)
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        print("| command | A fastest (median) [s] | B fastest (median) [s] | B / A |")
        print("|---|---:|---:|---:|")
        for name, arguments in commands(pathlib.Path(scratch)):
            times = {options.a: [], options.b: []}
            for _ in range(options.repeat):
                for executable in (options.a, options.b):
                    times[executable].append(cpu_seconds([executable] + arguments))
            a, b = times[options.a], times[options.b]
            print(f"| {name} | {min(a):.3f} ({statistics.median(a):.3f}) | {min(b):.3f} ({statistics.median(b):.3f}) "
                  f"| {min(b) / min(a):.3f} |")


if __name__ == "__main__":
    main()
