"""The reliability table both estimate benchmarks print (estimate_reliability.py,
state_estimate_reliability.py): per row, how many values were compared, the worst
and median ratio of true error to estimate, and the values left out (not
certified, or a reference too coarse to judge them)."""

import statistics


def new_row():
    return {"ratios": [], "uncertified": 0, "skipped": 0}


def print_table(first_column, rows):
    print(f"| {first_column} | compared | worst true/estimate | median | not certified | reference too coarse |")
    print("|---|---|---|---|---|---|")
    for label, entry in rows.items():
        ratios = entry["ratios"]
        worst = f"{max(ratios):.2f}" if ratios else "-"
        median = f"{statistics.median(ratios):.2g}" if ratios else "-"
        print(f"| {label} | {len(ratios)} | {worst} | {median} | {entry['uncertified']} | {entry['skipped']} |")
