#!/usr/bin/env python3
"""The blocking map: one panel per reading of the sticky wall, well depth
eps_cc (rows) x flow Peclet number (columns), each cell split into one tile
per seed, coloured by the run's outcome (study/Outcome.h, as clogsim report
classifies it) and labelled with its final k/k0. Reads the runs.csv of one or
more `clogsim report` folders; writes blocking_map.svg (open it in a browser)
and blocking_map.md (the table).
    python3 pipelines/blocking/map.py out/blocking_*/report/runs.csv -o out/blocking_map
Only python3's standard library."""
import argparse
import csv
import html
import os
import sys

COLOURS = {  # outcome -> tile colour
    "no deposit": "#d9ead3",
    "wall layer": "#9fc5e8",
    "transient blockage": "#f6b26b",
    "permanent blockage": "#cc0000",
}
READING = {"sticky": "immobilised (colloids.wall = sticky)",
           "sticky_sliding": "sliding (colloids.wall = sticky_sliding)"}


def read_runs(paths):
    runs = []
    for path in paths:
        try:
            with open(path) as f:
                rows = [line for line in f if not line.startswith("#")]
        except OSError as e:
            sys.exit(f"map.py: cannot read {path}: {e.strerror}")
        for r in csv.DictReader(rows):
            missing = {"wall", "eps_cc", "peclet", "seed", "outcome", "final_k_over_k0", "status"} - set(r)
            if missing:
                sys.exit(f"map.py: {path} is not a clogsim report runs.csv (no {', '.join(sorted(missing))})")
            runs.append(r)
    if not runs:
        sys.exit("map.py: no runs in " + ", ".join(paths))
    return runs


def number(text):
    return float(text) if text not in ("", "nan") else float("nan")


def label(v):
    return f"{v:g}"


def svg_map(runs, grid):
    walls = sorted({r["wall"] for r in runs} | set(grid["walls"]))
    eps = sorted({number(r["eps_cc"]) for r in runs} | set(grid["eps"]))
    pe = sorted({number(r["peclet"]) for r in runs} | set(grid["peclet"]))
    seeds = sorted({r["seed"] for r in runs} | set(grid["seeds"]), key=lambda s: int(s) if s.isdigit() else s)
    cw, ch, left, top, gap = 110, 64, 84, 60, 40
    pw = left + cw * len(pe)
    width = len(walls) * pw + (len(walls) - 1) * gap + 20
    height = top + ch * len(eps) + 110
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="12">', f'<rect width="{width}" height="{height}" fill="white"/>']
    for p, wall in enumerate(walls):
        x0 = 10 + p * (pw + gap)
        out.append(f'<text x="{x0 + left}" y="20" font-size="14" font-weight="bold">'
                   f'{html.escape(READING.get(wall, wall))}</text>')
        out.append(f'<text x="{x0 + left + cw * len(pe) / 2}" y="{top - 22}" text-anchor="middle">'
                   f'flow Peclet number</text>')
        for j, v in enumerate(pe):
            out.append(f'<text x="{x0 + left + cw * (j + 0.5)}" y="{top - 6}" text-anchor="middle">{label(v)}</text>')
        for i, e in enumerate(eps):
            y = top + ch * i
            out.append(f'<text x="{x0 + left - 8}" y="{y + ch / 2 + 4}" text-anchor="end">{label(e)} kT</text>')
            for j, v in enumerate(pe):
                x = x0 + left + cw * j
                cell = [r for r in runs if r["wall"] == wall and number(r["eps_cc"]) == e and number(r["peclet"]) == v]
                tw = cw / max(1, len(seeds))
                for k, s in enumerate(seeds):
                    r = next((r for r in cell if r["seed"] == s), None)
                    tx = x + k * tw
                    if r is None:
                        out.append(f'<rect x="{tx}" y="{y}" width="{tw}" height="{ch}" fill="#f3f3f3" stroke="white"/>')
                        out.append(f'<text x="{tx + tw / 2}" y="{y + ch / 2 + 4}" text-anchor="middle" '
                                   f'fill="#999">not run</text>')
                        continue
                    colour = COLOURS.get(r["outcome"], "#cccccc")
                    running = r["status"] != "finished"
                    out.append(f'<rect x="{tx}" y="{y}" width="{tw}" height="{ch}" fill="{colour}" stroke="white"'
                               + (' fill-opacity="0.45"' if running else "") + "/>")
                    k0 = number(r["final_k_over_k0"])
                    out.append(f'<text x="{tx + tw / 2}" y="{y + ch / 2}" text-anchor="middle">'
                               f'{k0:.2f}</text>')
                    out.append(f'<text x="{tx + tw / 2}" y="{y + ch / 2 + 15}" text-anchor="middle" font-size="10">'
                               f'seed {html.escape(s)}</text>')
        out.append(f'<text x="{x0 + 4}" y="{top + ch * len(eps) / 2}" transform="rotate(-90 {x0 + 12} '
                   f'{top + ch * len(eps) / 2})" text-anchor="middle">eps_cc</text>')
    y = top + ch * len(eps) + 30
    x = 10
    for name, colour in COLOURS.items():
        out.append(f'<rect x="{x}" y="{y}" width="16" height="16" fill="{colour}"/>')
        out.append(f'<text x="{x + 22}" y="{y + 13}">{name}</text>')
        x += 40 + 8 * len(name)
    out.append(f'<text x="10" y="{y + 40}">number in a tile: final k/k0 (mean over the last tenth of the run); '
               f'pale: still running</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def table(runs):
    lines = ["| wall | eps_cc (kT) | Pe | seed | status | outcome | final k/k0 | deposited | duration (h) |",
             "|---|---|---|---|---|---|---|---|---|"]
    key = lambda r: (r["wall"], number(r["eps_cc"]), number(r["peclet"]), r["seed"])
    for r in sorted(runs, key=key):
        dep = number(r.get("deposited_fraction", "nan"))
        dur = number(r.get("duration", "nan"))
        lines.append(f'| {r["wall"]} | {label(number(r["eps_cc"]))} | {label(number(r["peclet"]))} | {r["seed"]} | '
                     f'{r["status"]} | {r["outcome"]} | {number(r["final_k_over_k0"]):.3f} | {100 * dep:.0f} % | '
                     f'{dur:.1f} |')
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs_csv", nargs="+", help="runs.csv of clogsim report folders")
    ap.add_argument("-o", "--output", default="out/blocking_map", help="folder for blocking_map.svg and .md")
    ap.add_argument("--eps", default="5,10,20", help="well depths of the map's rows (kT), shown even when not run")
    ap.add_argument("--peclet", default="1,2,5,10", help="Peclet numbers of the map's columns")
    ap.add_argument("--seeds", default="1,2", help="seeds of each cell")
    ap.add_argument("--walls", default="sticky,sticky_sliding", help="wall readings, one panel each")
    a = ap.parse_args()
    try:
        grid = {"eps": [float(v) for v in a.eps.split(",") if v], "peclet": [float(v) for v in a.peclet.split(",") if v],
                "seeds": [v for v in a.seeds.split(",") if v], "walls": [v for v in a.walls.split(",") if v]}
    except ValueError as e:
        sys.exit(f"map.py: --eps and --peclet take comma-separated numbers ({e})")
    runs = read_runs(a.runs_csv)
    os.makedirs(a.output, exist_ok=True)
    with open(os.path.join(a.output, "blocking_map.svg"), "w") as f:
        f.write(svg_map(runs, grid))
    with open(os.path.join(a.output, "blocking_map.md"), "w") as f:
        f.write(table(runs))
    print(f"map.py: {len(runs)} runs -> {a.output}/blocking_map.svg, blocking_map.md")


if __name__ == "__main__":
    main()
