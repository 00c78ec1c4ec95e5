#!/usr/bin/env python3
"""Where a platebif run allocates its large blocks: every malloc of at least 128 KiB (glibc's default
mmap threshold, the blocks whose pages a process without the CLI's heap setting faults in anew), summed by
the call stack that asked for it.

    python3 bench/large_allocations.py [--frames 3] build/platebif [--frames 3] modes --scene scenes/square_plate_rest.ini

A malloc wrapper (compiled here with cc, loaded by LD_PRELOAD) records each large block's size and the
return addresses of its callers; addr2line names them. Prints the total and the 15 largest call sites
(MB summed over the run, number of blocks, innermost caller first).
"""

import argparse
import collections
import os
import pathlib
import subprocess
import sys
import tempfile

WRAPPER = r"""
#define _GNU_SOURCE
#include <dlfcn.h>
#include <execinfo.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#define DEPTH 8
#define SLOTS 8192
typedef struct { void* pc[DEPTH]; size_t bytes, count; } Site;
static Site sites[SLOTS];
static void* (*next_malloc)(size_t);
static __thread int inside;
static void Record(size_t size) {
  void* frames[DEPTH + 2];
  const int n = backtrace(frames, DEPTH + 2);
  uintptr_t hash = 0;
  for (int i = 2; i < n; ++i) hash = hash * 31 + (uintptr_t)frames[i];
  for (size_t k = 0; k < SLOTS; ++k) {
    Site* site = &sites[(hash + k) % SLOTS];
    int same = site->count != 0;
    for (int i = 0; same && i < DEPTH; ++i) same = site->pc[i] == (i + 2 < n ? frames[i + 2] : 0);
    if (site->count == 0) for (int i = 0; i < DEPTH; ++i) site->pc[i] = i + 2 < n ? frames[i + 2] : 0;
    if (site->count == 0 || same) { site->bytes += size; site->count++; return; }
  }
}
void* malloc(size_t size) {
  if (!next_malloc) next_malloc = (void* (*)(size_t))dlsym(RTLD_NEXT, "malloc");
  if (size >= 131072 && !inside) { inside = 1; Record(size); inside = 0; }
  return next_malloc(size);
}
__attribute__((destructor)) static void Dump(void) {
  FILE* out = fopen(getenv("LARGE_ALLOCATIONS_OUT"), "w");
  if (!out) return;
  for (size_t k = 0; k < SLOTS; ++k) {
    if (!sites[k].count) continue;
    fprintf(out, "%zu %zu", sites[k].bytes, sites[k].count);
    for (int i = 0; i < DEPTH; ++i) {
      Dl_info info;
      void* pc = sites[k].pc[i];
      if (pc && dladdr(pc, &info) && info.dli_fname && strstr(info.dli_fname, "platebif"))
        fprintf(out, " 0x%lx", (unsigned long)((char*)pc - (char*)info.dli_fbase) - 1);
      else
        fprintf(out, " -");
    }
    fprintf(out, "\n");
  }
  fclose(out);
}
"""


def frames_options_first(words):
    """words with every --frames option that stands before the command (before or after the executable) moved
    to the front, so argparse's remainder holds the command alone: `build/platebif --frames 5 modes ...` ran
    `platebif --frames 5 modes ...`, which fails, and summed nothing."""
    options, others = [], []
    k = 0
    while k < len(words) and (words[k].startswith("--frames") or len(others) < 1):
        width = 2 if words[k] == "--frames" else 1
        (options if words[k].startswith("--frames") else others).extend(words[k:k + width])
        k += width
    return options + others + words[k:]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    parser.add_argument("--frames", type=int, default=3, help="callers named per site")
    parser.add_argument("platebif")
    parser.add_argument("arguments", nargs=argparse.REMAINDER)
    arguments = parser.parse_args(frames_options_first(sys.argv[1:]))
    with tempfile.TemporaryDirectory() as scratch_name:
        scratch = pathlib.Path(scratch_name)
        (scratch / "wrapper.c").write_text(WRAPPER)
        wrapper = scratch / "wrapper.so"
        subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-o", str(wrapper), str(scratch / "wrapper.c"), "-ldl"],
                       check=True)
        table = scratch / "sites.txt"
        environment = {**os.environ, "LD_PRELOAD": str(wrapper), "LARGE_ALLOCATIONS_OUT": str(table)}
        completed = subprocess.run([arguments.platebif, *arguments.arguments], env=environment, capture_output=True,
                                   text=True, check=False)
        if completed.returncode != 0:
            sys.exit(f"large_allocations.py: {arguments.platebif} {' '.join(arguments.arguments)} exited with "
                     f"{completed.returncode}:\n{completed.stderr}")
        rows = [line.split() for line in table.read_text().splitlines()]
    addresses = sorted({a for row in rows for a in row[2:] if a != "-"})
    lines = subprocess.run(["addr2line", "-f", "-C", "-e", arguments.platebif, *addresses], capture_output=True,
                           text=True, check=True).stdout.splitlines()
    names = {a: lines[2 * i].replace("(anonymous namespace)::", "").split("(")[0] for i, a in enumerate(addresses)}
    total, count = collections.Counter(), collections.Counter()
    for row in rows:
        site = " < ".join([names[a] for a in row[2:] if a != "-"][:arguments.frames])
        total[site] += int(row[0])
        count[site] += int(row[1])
    print(f"{sum(total.values()) / 1e6:.1f} MB in {sum(count.values())} blocks of >= 128 KiB")
    for site, size in total.most_common(15):
        print(f"{size / 1e6:8.1f} MB {count[site]:6d}  {site}")


if __name__ == "__main__":
    main()
