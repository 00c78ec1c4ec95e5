#!/usr/bin/env python3
"""The reliability of platebif's discretization error estimates.

For a grid of scenes (aspect ratio c, Poisson's ratio nu, translation and
rotation, both eta-parities) every reported critical load and frequency of a
coarse Legendre plate (ritz.nx = ritz.ny = N, estimated from the runs N - 6,
N - 4, N - 2, N) is compared with the same value of a far more accurate run of
a different family (the corner-enriched basis at 14 x 14); the strip's values
at nx = N with the strip at nx = 48 (converged to rounding). A comparison is
kept only where the reference's own estimate is below a tenth of the true
error, so the reference's error cannot hide in the ratio.

Prints a Markdown table of true error / estimate (worst and median) per
family and quantity, and the count of values the program declined to certify.

    python3 bench/estimate_reliability.py [build/platebif] > bench/ESTIMATE_RELIABILITY.md
"""
import json
import subprocess
import sys

import reliability_table

PLATEBIF = sys.argv[1] if len(sys.argv) > 1 else "build/platebif"


def modes(args):
    out = subprocess.run([PLATEBIF, "modes", "--json", "--modes.count", "3"] + args,
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def keyed(result, key, value_name):
    table = {}
    counters = {}
    for item in result[key]:
        sym = item["symmetry"]
        counters[sym] = counters.get(sym, 0) + 1
        table[(sym, counters[sym])] = item
    return table


def compare(coarse, fine, key, value_name, rows, label):
    reference = keyed(fine, key, value_name)
    for index, item in keyed(coarse, key, value_name).items():
        target = reference.get(index)
        if target is None:
            continue
        truth = abs(item[value_name] - target[value_name]) / abs(target[value_name])
        entry = rows.setdefault(label, reliability_table.new_row())
        if item["error_estimate"] is None:
            entry["uncertified"] += 1
            continue
        if target["error_estimate"] is None or target["error_estimate"] > truth / 10:
            entry["skipped"] += 1
            continue
        entry["ratios"].append(truth / item["error_estimate"])


def main():
    rows = {}
    scenes = []
    for c in (0.25, 0.5, 1.0, 2.0, 4.0):
        for nu in (0.0, 0.3, 0.49):
            scenes.append(["--scene.kind", "translation", "--motion.p", "2", "--plate.c", str(c), "--plate.nu", str(nu)])
            scenes.append(["--scene.kind", "rotation", "--motion.r", "-2", "--motion.gamma2", "1",
                           "--plate.c", str(c), "--plate.nu", str(nu)])
    for scene in scenes:
        kind = scene[1]
        fine = modes(scene + ["--ritz.basis", "enriched", "--ritz.nx", "14", "--ritz.ny", "14"])
        for n in (12, 14, 16):
            coarse = modes(scene + ["--ritz.nx", str(n), "--ritz.ny", str(n)])
            compare(coarse, fine, "critical_loads", "lambda", rows, f"legendre plate, {kind}, critical loads")
            compare(coarse, fine, "frequencies", "varpi2", rows, f"legendre plate, {kind}, varpi^2")
    for kind_args, kind in ((["--scene.kind", "translation", "--motion.p", "2"], "translation"),
                            (["--scene.kind", "rotation", "--motion.r", "-2", "--motion.gamma2", "1"], "rotation")):
        fine = modes(kind_args + ["--plate.model", "strip", "--ritz.nx", "48"])
        for n in (10, 12, 14, 16, 18):
            coarse = modes(kind_args + ["--plate.model", "strip", "--ritz.nx", str(n)])
            compare(coarse, fine, "critical_loads", "lambda", rows, f"legendre strip, {kind}, critical loads")
            compare(coarse, fine, "frequencies", "varpi2", rows, f"legendre strip, {kind}, varpi^2")
    reliability_table.print_table("family, scene, quantity", rows)


if __name__ == "__main__":
    main()
