#!/usr/bin/env python3
"""How well one box of the blocking map predicts another: pairs the runs of
two maps by wall reading, eps_cc, Peclet number and seed, and prints a table
(outcome class and final k/k0 in each box) and the summary: how many classes
agree, the mean and largest difference of final k/k0, the bias, the
correlation, and the noise floor to judge them by (the mean difference
between the two seeds of a cell, within each box).
    python3 pipelines/blocking/compare.py --a out/blocking_quick_*/report/runs.csv \\
        --b out/blocking_immobilised/report/runs.csv out/blocking_sliding/report/runs.csv
Writes the table and summary as markdown to stdout (or -o FILE). Only python3's
standard library."""
import argparse
import importlib.util
import math
import os
import sys

_spec = importlib.util.spec_from_file_location("blocking_map", os.path.join(os.path.dirname(__file__), "map.py"))
_map = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_map)
number, label = _map.number, _map.label


def finished_by_cell(paths):
    runs = {}
    for r in _map.read_runs(paths):
        if r["status"] != "finished":
            continue
        runs[(r["wall"], number(r["eps_cc"]), number(r["peclet"]), r["seed"])] = r
    return runs


def pearson(xs, ys):
    n = len(xs)
    if n < 3:
        return float("nan")
    mx, my = sum(xs) / n, sum(ys) / n
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx = sum((x - mx) ** 2 for x in xs)
    syy = sum((y - my) ** 2 for y in ys)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else float("nan")


def seed_spread(runs):
    """Mean |k/k0(seed a) - k/k0(seed b)| over the cells with two finished seeds."""
    cells = {}
    for (wall, eps, pe, seed), r in runs.items():
        cells.setdefault((wall, eps, pe), []).append(number(r["final_k_over_k0"]))
    diffs = [abs(v[0] - v[1]) for v in cells.values() if len(v) == 2]
    return (sum(diffs) / len(diffs), len(diffs)) if diffs else (float("nan"), 0)


def report(a, b, name_a, name_b):
    common = sorted(set(a) & set(b))
    if not common:
        sys.exit("compare.py: the two maps have no finished run in common (same wall, eps_cc, Pe and seed)")
    lines = [f"| wall | eps_cc (kT) | Pe | seed | outcome, {name_a} | outcome, {name_b} | k/k0, {name_a} | "
             f"k/k0, {name_b} | difference |", "|---|---|---|---|---|---|---|---|---|"]
    ka, kb, agree = [], [], 0
    for key in common:
        ra, rb = a[key], b[key]
        va, vb = number(ra["final_k_over_k0"]), number(rb["final_k_over_k0"])
        ka.append(va)
        kb.append(vb)
        agree += ra["outcome"] == rb["outcome"]
        wall, eps, pe, seed = key
        lines.append(f"| {wall} | {label(eps)} | {label(pe)} | {seed} | {ra['outcome']} | {rb['outcome']} | "
                     f"{va:.3f} | {vb:.3f} | {va - vb:+.3f} |")
    diffs = [x - y for x, y in zip(ka, kb)]
    spread_a, cells_a = seed_spread(a)
    spread_b, cells_b = seed_spread(b)
    n = len(common)
    lines += [
        "",
        f"* runs in both maps: {n}; outcome classes agree in {agree} of {n}",
        f"* final k/k0, {name_a} - {name_b}: mean {sum(diffs) / n:+.3f} (bias), mean |difference| "
        f"{sum(abs(d) for d in diffs) / n:.3f}, largest |difference| {max(abs(d) for d in diffs):.3f}",
        f"* correlation of final k/k0 over the runs: {pearson(ka, kb):.2f}",
        f"* noise floor, mean |seed 1 - seed 2| of a cell: {spread_a:.3f} in {name_a} ({cells_a} cells), "
        f"{spread_b:.3f} in {name_b} ({cells_b} cells)",
    ]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--a", nargs="+", required=True, help="runs.csv of the predicting map (e.g. the quick box)")
    ap.add_argument("--b", nargs="+", required=True, help="runs.csv of the map it predicts")
    ap.add_argument("--name-a", default="quick", help="name of map a in the table")
    ap.add_argument("--name-b", default="default", help="name of map b in the table")
    ap.add_argument("-o", "--output", help="write the markdown here instead of stdout")
    args = ap.parse_args()
    text = report(finished_by_cell(args.a), finished_by_cell(args.b), args.name_a, args.name_b)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)
        print(f"compare.py: -> {args.output}")
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
