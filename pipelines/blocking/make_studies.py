#!/usr/bin/env python3
"""Writes the study files of the blocking map: one per wall reading and box
(default: map.toml, 50 x 100; quick: quick.toml, 50 x 25; large: large.toml,
75 x 150), each with every well depth, flow Peclet number and seed of the map
as one [[run]]. Re-run after changing the grid:
    python3 pipelines/blocking/make_studies.py
"""
from pathlib import Path

EPS = [5, 10, 20]          # eps_cc, kT
PECLET = [1, 2, 5, 10]     # flow Peclet number v R / D
SEEDS = [1, 2]
WALLS = {"immobilised": "sticky", "sliding": "sticky_sliding"}
BOXES = {
    "": ("map.toml", "calibration.toml", "default map"),
    "quick_": ("quick.toml", "calibration_quick.toml", "quick box"),
    "large_": ("large.toml", "../study/calibration.toml", "large box"),
}
# k0 of each box at Pe = 10, measured once by a long clean run (clogsim measure k0
# -c <preset> -c <calibration> --set flow.k0=reference --set flow.peclet=10
# --set flow.k0_steps=100000);
# the clean channel is linear in the driving (Re << 1), so k0 at Pe is
# k0(10) Pe / 10, with the same relative error at every Pe.
K0_AT_PE10 = {"": 0.5842652, "quick_": 0.5551675, "large_": 0.3695144}

here = Path(__file__).resolve().parent
for prefix, (preset, calibration, label) in BOXES.items():
    if K0_AT_PE10[prefix] is None:
        print(f"{label}: k0 not measured yet, skipped")
        continue
    for reading, wall in WALLS.items():
        name = f"{prefix}{reading}"
        lines = [
            f"# The blocking map ({label}, {preset}), {reading} reading of the sticky wall",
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
                    k0 = K0_AT_PE10[prefix] * pe / 10
                    lines += ["", "[[run]]", f'name = "eps{eps:02d}_pe{pe:02d}_s{seed}"',
                              f'set = ["colloids.eps_cc={eps}", "flow.peclet={pe}", "run.seed={seed}", '
                              f'"flow.k0_value={k0:.7g}"]']
        (here / f"{name}.toml").write_text("\n".join(lines) + "\n")
        print(f"wrote {name}.toml")
