#!/usr/bin/env python3
"""The Python module's overhead against the C++ call, measured in one run.

    PYTHONPATH=build/python python3 bench/python_overhead.py [--repeat N] [--executable build/platebif]

For the same `modes` (the strip, a fixed-size plate, a plate at the default tolerance 1e-8)
three routes are timed N times each, interleaved (raw, module, process, raw, ...) so that a
change of the machine's load falls on all three alike; the table gives the fastest of the N
(the least disturbed, as bench/RESULTS.md's other tables) and the median:
  module   platebif.modes(scene): the command in-process, its JSON parsed into a ModesResult with NumPy arrays;
  raw      platebif._platebif.run([...]): the same command in-process, its JSON left as text;
  process  build/platebif modes ... --json started as a process (subprocess.run) and its JSON parsed;
and alone, the module's own work on the command's JSON (json.loads and the ModesResult with its
arrays, the median of 200), which the difference module - raw measures only within the noise.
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
    ("strip, tol 1e-8 (legendre 28)", {"scene.kind": "translation", "plate.model": "strip"}),
    ("plate c = 0.5, legendre 10 x 10 (n = 100)",
     {"scene.kind": "translation", "plate.c": 0.5, "ritz.nx": 10, "ritz.ny": 10}),
    ("plate c = 0.5, tol 1e-8 (enriched 12 x 12)", {"scene.kind": "translation", "plate.c": 0.5}),
]


def wall_seconds(function):
    started = time.perf_counter()
    function()
    return time.perf_counter() - started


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
    _, report, _ = _platebif.run(arguments)
    parse = statistics.median(wall_seconds(lambda: platebif.ModesResult(json.loads(report))) for _ in range(200))
    routes = (("raw", raw), ("module", module), ("process", process))
    times = {name: [] for name, _ in routes}
    times["parse"] = [parse]
    for _ in range(repeat):
        for name, function in routes:
            times[name].append(wall_seconds(function))
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=11)
    parser.add_argument("--executable", default=os.environ.get("PLATEBIF_EXECUTABLE",
                                                               str(REPOSITORY / "build" / "platebif")))
    options = parser.parse_args()
    print(f"{options.repeat} runs of each route, interleaved; wall time [ms], fastest (median); load average "
          f"{os.getloadavg()[0]:.1f} at the start\n")
    print("| modes on | raw in-process | platebif.modes() | module / raw | JSON to ModesResult | process "
          "| process / raw |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, scene in CASES:
        times = measure(scene, options.repeat, options.executable)
        fastest = {route: min(values) * 1e3 for route, values in times.items()}
        median = {route: statistics.median(values) * 1e3 for route, values in times.items()}
        raw, module, process = fastest["raw"], fastest["module"], fastest["process"]
        print(f"| {name} | {raw:.2f} ({median['raw']:.2f}) | {module:.2f} ({median['module']:.2f}) "
              f"| {module / raw:.3f} | {fastest['parse']:.3f} | {process:.2f} ({median['process']:.2f}) "
              f"| {process / raw:.2f} |")


if __name__ == "__main__":
    main()
