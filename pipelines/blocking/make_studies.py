#!/usr/bin/env python3
"""Writes the study files of the blocking map: one per wall reading and box
(full: map.toml, quick: quick.toml), each with every well depth, flow Peclet
number and seed of the map as one [[run]]. Re-run after changing the grid:
    python3 pipelines/blocking/make_studies.py
"""
from pathlib import Path

EPS = [5, 10, 20]          # eps_cc, kT
PECLET = [1, 2, 5, 10]     # flow Peclet number v R / D
SEEDS = [1, 2]
WALLS = {"immobilised": "sticky", "sliding": "sticky_sliding"}
BOXES = {"": ("map.toml", "../study/calibration.toml"), "quick_": ("quick.toml", "calibration_quick.toml")}

here = Path(__file__).resolve().parent
for prefix, (preset, calibration) in BOXES.items():
    for reading, wall in WALLS.items():
        name = f"{prefix}{reading}"
        lines = [
            f"# The blocking map ({'quick box' if prefix else 'full map'}), {reading} reading of the sticky wall",
            f"# (colloids.wall = {wall}): eps_cc x flow Peclet number x seed, {len(EPS) * len(PECLET) * len(SEEDS)} runs.",
            "# Written by make_studies.py; run by run.sh.",
            "[study]",
            f'name = "blocking_{name}"',
            f'config = ["{preset}", "{calibration}"]',
            f'set = ["colloids.wall={wall}"]',
        ]
        # Seed by seed: a map stopped early has every cell once.
        for seed in SEEDS:
            for eps in EPS:
                for pe in PECLET:
                    lines += ["", "[[run]]", f'name = "eps{eps:02d}_pe{pe:02d}_s{seed}"',
                              f'set = ["colloids.eps_cc={eps}", "flow.peclet={pe}", "run.seed={seed}"]']
        (here / f"{name}.toml").write_text("\n".join(lines) + "\n")
        print(f"wrote {name}.toml")
