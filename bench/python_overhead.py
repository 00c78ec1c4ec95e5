#!/usr/bin/env python3
"""The Python module's overhead against the C++ call, measured in one run.

    PYTHONPATH=build/python python3 bench/python_overhead.py [--repeat N] [--executable build/platebif]

For the same `modes` (the strip, a fixed-size plate, a plate at the default tolerance 1e-8)
three routes are timed, each the median of N runs:
  module   platebif.modes(scene): the command in-process, its JSON parsed into a ModesResult with NumPy arrays;
  raw      platebif._platebif.run([...]): the same command in-process, its JSON left as text;
  process  build/platebif modes ... --json started as a process (subprocess.run) and its JSON parsed.
Prints a Markdown table (bench/RESULTS.md holds the current one).
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import time

import platebif
from platebif import _platebif

REPOSITORY = pathlib.Path(__file__).resolve().parents[1]
CASES = [
    ("strip, tol 1e-8 (legendre 10)", {"scene.kind": "translation", "plate.model": "strip"}),
    ("plate c = 0.5, legendre 10 x 10 (n = 100)",
     {"scene.kind": "translation", "plate.c": 0.5, "ritz.nx": 10, "ritz.ny": 10}),
    ("plate c = 0.5, tol 1e-8 (enriched 12 x 12)", {"scene.kind": "translation", "plate.c": 0.5}),
]


def median_seconds(function, repeat):
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        function()
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def measure(scene, repeat, executable):
    arguments = ["modes"] + platebif.Scene(scene).arguments("modes") + ["--json"]

    def module():
        platebif.modes(scene)

    def raw():
        code, _, _ = _platebif.run(arguments)
        assert code == 0

    def process():
        completed = subprocess.run([executable] + arguments, capture_output=True, text=True, check=True)
        json.loads(completed.stdout)

    raw()  # warm: first-touch of the heap, the same for every route
    return {name: median_seconds(function, repeat) for name, function in
            (("raw", raw), ("module", module), ("process", process))}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=11)
    parser.add_argument("--executable", default=os.environ.get("PLATEBIF_EXECUTABLE",
                                                               str(REPOSITORY / "build" / "platebif")))
    options = parser.parse_args()
    print(f"median of {options.repeat} runs each; module and raw in this Python process, process = a new "
          "platebif process per run\n")
    print("| modes on | raw in-process [ms] | platebif.modes() [ms] | module - raw [ms] | module / raw "
          "| process [ms] | process / raw |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, scene in CASES:
        seconds = measure(scene, options.repeat, options.executable)
        raw, module, process = seconds["raw"], seconds["module"], seconds["process"]
        print(f"| {name} | {raw * 1e3:.2f} | {module * 1e3:.2f} | {(module - raw) * 1e3:.2f} | {module / raw:.3f} "
              f"| {process * 1e3:.2f} | {process / raw:.2f} |")


if __name__ == "__main__":
    main()
