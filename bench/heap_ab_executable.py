#!/usr/bin/env python3
"""Whole `platebif trace` and `platebif modes` runs of the shipped scenes with and without the CLI's heap
setting (io/heap_tuning.h), interleaved: CPU time (user + system of the child) per run.

    python3 bench/heap_ab_executable.py build/platebif [--repeat 3]

The CLI always calls KeepLargeBlocksOnHeap (mallopt); the "glibc" runs preload a mallopt that does
nothing (compiled here with cc), so the process keeps glibc's default mmap and trim thresholds, as a
library user who never calls it would. Prints per command the fastest of the repeats in each mode
and glibc / kept.
"""

import argparse
import pathlib
import resource
import subprocess
import tempfile

REPOSITORY = pathlib.Path(__file__).resolve().parents[1]
NO_MALLOPT = "int mallopt(int param, int value) { (void)param; (void)value; return 1; }\n"


def commands(scratch):
    runs = []
    for scene in sorted((REPOSITORY / "scenes").glob("*.ini")):
        runs.append((f"modes {scene.name}", ["modes", "--scene", str(scene)]))
        runs.append((f"trace {scene.name}",
                     ["trace", "--scene", str(scene), "--quiet", "--force", "--out", str(scratch / scene.stem)]))
    return runs


def cpu_seconds(arguments, environment):
    """CPU seconds of one run; None when the command refuses the scene (trace of a rest scene)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    completed = subprocess.run(arguments, capture_output=True, check=False, env=environment)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if completed.returncode == 2:
        return None
    completed.check_returncode()
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("platebif")
    parser.add_argument("--repeat", type=int, default=3)
    arguments = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch_name:
        scratch = pathlib.Path(scratch_name)
        source = scratch / "no_mallopt.c"
        source.write_text(NO_MALLOPT)
        preload = scratch / "no_mallopt.so"
        subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-o", str(preload), str(source)], check=True)
        modes = {"kept": {}, "glibc": {"LD_PRELOAD": str(preload)}}
        times = {}
        for name, command in commands(scratch):
            for _ in range(arguments.repeat):
                for mode, extra in modes.items():
                    seconds = cpu_seconds([arguments.platebif, *command], {**extra, "PATH": "/usr/bin:/bin"})
                    if seconds is not None:
                        times.setdefault((name, mode), []).append(seconds)
        print("| command | kept blocks [s] | glibc defaults [s] | glibc / kept |")
        print("|---|---|---|---|")
        for name, _ in commands(scratch):
            if (name, "kept") not in times:
                continue
            kept, glibc = min(times[(name, "kept")]), min(times[(name, "glibc")])
            print(f"| {name} | {kept:.3f} | {glibc:.3f} | {glibc / kept:.2f} |")


if __name__ == "__main__":
    main()
