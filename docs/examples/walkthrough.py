#!/usr/bin/env python3
"""The README walkthrough's picture from Python: the bifurcation diagram of the shipped scene
scenes/paper_translation.ini, traced by the platebif module and drawn with Matplotlib.

    PYTHONPATH=build/python python3 docs/examples/walkthrough.py [OUT.png]

(default OUT: walkthrough_bifurcation.png). As `platebif plot` draws it: the load p against the
diagram's observable (the free corner's deflection W(1, 0)/h), stable solid, unstable dashed,
and the located pitchfork marked with its load.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import platebif  # noqa: E402

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]
COLOURS = {"primary": "black", "bif1+": "#0072b2", "bif1-": "#d55e00"}


def segments(table, column):
    """The branch cut where its stability changes: (loads, observable, stable) per run of rows."""
    stable = table["stable"]
    cuts = np.flatnonzero(np.diff(stable)) + 1
    for start, stop in zip(np.r_[0, cuts], np.r_[cuts, len(table)]):
        # each run ends on the next one's first row, so the line has no gap
        stop_row = min(stop + 1, len(table))
        yield table["lambda"][start:stop_row], table[column][start:stop_row], bool(stable[start])


def main(out):
    diagram = platebif.trace(REPOSITORY / "scenes" / "paper_translation.ini", table="numpy")
    observable = diagram.summary["observable"]
    figure, axes = plt.subplots(figsize=(10, 7))
    for label, table in diagram.branches.items():
        for loads, values, stable in segments(table, observable):
            axes.plot(values, loads, color=COLOURS.get(label, "grey"), linestyle="-" if stable else "--",
                      label=label if stable or label != "primary" else None)
    for point in diagram.special_points:
        axes.plot([point.get(observable, 0.0)], [point.lambda_], "ko")
        axes.annotate(f"{point.type}, p = {point.lambda_:.6g} (A = {point.physical:.6g} m/s²)",
                      (point.get(observable, 0.0), point.lambda_), textcoords="offset points", xytext=(10, -12))
    scene, disc = diagram.scene, diagram.discretization
    axes.set_title(f"Bifurcation diagram: {scene['kind']}, c = {scene['c']:g}, ν = {scene['nu']:g}; "
                   f"{disc['basis']} basis {disc['nx']} × {disc['ny']}")
    axes.set_xlabel("free corner deflection W(1, 0)/h" if observable == "corner" else observable)
    axes.set_ylabel("p = ρhAa³/D")
    axes.plot([], [], color="grey", linestyle="-", label="stable")
    axes.plot([], [], color="grey", linestyle="--", label="unstable")
    axes.grid(True, linestyle=":")
    axes.legend(loc="upper center")
    figure.savefig(out, dpi=100)
    print(f"bifurcation diagram written to {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "walkthrough_bifurcation.png")
