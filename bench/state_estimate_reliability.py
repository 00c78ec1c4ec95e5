#!/usr/bin/env python3
"""The reliability of the error estimates of the states along trace's branches.

Every certified `tip_error` and `varpi2_error` of a coarse trace (branch CSVs,
docs/outputs.md) is compared with the true error against a far more accurate
trace of a different discretization at the same load (rows are matched by
lambda to 1e-12 relative; rows without a match are not compared):

- the strip (translation, p to 2 p_c; rotation r = -2) at nx = 14, 16, 18
  against nx = 40, converged to rounding (geometric convergence): tips,
  frequencies along the trivial and the buckled branches;
- Poisson-free plates (nu = 0, c = 0.5, 1, 2; Legendre 12 x 12 .. 16 x 16)
  against the strip at nx = 40: at nu = 0 the plate's first buckled states are
  cylindrical and equal to the strip's (docs/model.md 7), tips only;
- Legendre plates (c = 0.5, 1, 2; nu = 0.3; 12 x 12 .. 16 x 16) along the
  trivial branch against the corner-enriched basis at 14 x 14 (about 1e-9 from
  the exact values at c = 1, docs/accuracy.md), frequencies.

`varpi2_error` is the worst estimate of a row's frequencies; it is compared
with the worst true error of the row. A comparison is kept only where the
reference's own estimate is below a tenth of the true error.

    python3 bench/state_estimate_reliability.py [build/platebif]
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

import reliability_table

PLATEBIF = sys.argv[1] if len(sys.argv) > 1 else "build/platebif"


def trace(args, directory):
    subprocess.run([PLATEBIF, "trace", "--quiet", "--out", directory] + args, check=True,
                   capture_output=True, text=True)
    branches = {}
    for name in os.listdir(directory):
        if name.startswith("branch_") and name.endswith(".csv"):
            label = name[len("branch_"):-len(".csv")].split("_", 1)[1]
            with open(os.path.join(directory, name)) as handle:
                branches[label] = [row for row in csv.DictReader(handle) if row["type"] in ("0", "9")]
    return branches


def number(text):
    value = float(text)
    return value if math.isfinite(value) else None


def varpi2(row):
    values = []
    k = 1
    while f"varpi_{k}" in row:
        varpi = float(row[f"varpi_{k}"])
        values.append(math.copysign(varpi * varpi, varpi))
        k += 1
    return values


def match(rows, load):
    for row in rows:
        if abs(float(row["lambda"]) - load) <= 1e-12 * max(1.0, abs(load)):
            return row
    return None


def compare(coarse, fine, label, table, tips=True, frequencies=True):
    for branch, rows in coarse.items():
        reference_rows = fine.get(branch)
        if reference_rows is None:
            continue
        kind = "trivial" if branch == "primary" else "buckled"
        for row in rows:
            target = match(reference_rows, float(row["lambda"]))
            if target is None:
                continue
            checks = []
            if tips and kind == "buckled" and float(target["tip"]) != 0.0:
                tip, reference = abs(float(row["tip"])), abs(float(target["tip"]))
                checks.append(("tip", abs(tip - reference) / reference, number(row["tip_error"]),
                               number(target["tip_error"])))
            if frequencies:
                truth = max(abs(a - b) / abs(b) for a, b in zip(varpi2(row), varpi2(target)) if b != 0.0)
                checks.append(("varpi^2 (worst of a row)", truth, number(row["varpi2_error"]),
                               number(target["varpi2_error"])))
            for quantity, truth, estimate, reference_estimate in checks:
                entry = table.setdefault(f"{label}, {kind} branch, {quantity}",
                                         reliability_table.new_row())
                if estimate is None:
                    entry["uncertified"] += 1
                elif reference_estimate is None or reference_estimate > truth / 10:
                    entry["skipped"] += 1
                elif truth > 0 or estimate > 0:
                    entry["ratios"].append(truth / estimate)


def main():
    table = {}
    with tempfile.TemporaryDirectory() as scratch:
        def run(args, name):
            return trace(args, os.path.join(scratch, name))

        for kind, args in (("translation", ["--scene.kind", "translation"]),
                           ("rotation", ["--scene.kind", "rotation", "--motion.r", "-2"])):
            fine = run(args + ["--plate.model", "strip", "--ritz.nx", "40"], f"strip40_{kind}")
            for nx in (14, 16, 18):
                coarse = run(args + ["--plate.model", "strip", "--ritz.nx", str(nx)], f"strip{nx}_{kind}")
                compare(coarse, fine, f"legendre strip, {kind}", table)
        strip = run(["--scene.kind", "translation", "--plate.model", "strip", "--plate.nu", "0",
                     "--ritz.nx", "40"], "strip40_nu0")
        for c in ("0.5", "1", "2"):
            for n in (12, 14, 16):
                coarse = run(["--scene.kind", "translation", "--plate.c", c, "--plate.nu", "0", "--ritz.basis",
                              "legendre", "--ritz.nx", str(n), "--ritz.ny", str(n)], f"plate{c}_{n}_nu0")
                compare(coarse, strip, "legendre plate nu = 0 against the strip", table, frequencies=False)
        for c in ("0.5", "1", "2"):
            args = ["--scene.kind", "translation", "--plate.c", c, "--plate.nu", "0.3"]
            fine = run(args + ["--ritz.basis", "enriched", "--ritz.nx", "14", "--ritz.ny", "14"], f"enr{c}")
            for n in (12, 14, 16):
                coarse = run(args + ["--ritz.basis", "legendre", "--ritz.nx", str(n), "--ritz.ny", str(n)],
                             f"leg{c}_{n}")
                compare({"primary": coarse["primary"]}, fine, "legendre plate nu = 0.3 against enriched 14 x 14",
                        table, tips=False)
    reliability_table.print_table("family, scene, branch, quantity", table)


if __name__ == "__main__":
    main()
