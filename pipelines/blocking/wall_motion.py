#!/usr/bin/env pvpython
"""How far the discs bound to a wall move along it between saved steps of a
run (sticky_sliding: they slide; sticky: they do not). Reads the run folder's
colloids/*.vtu; prints, per saved step, the discs on a wall in both that step
and the one before, their mean and largest |dy| and the largest |dx| (which
the sliding wall keeps at 0).
    pvpython pipelines/blocking/wall_motion.py out/deposition_sliding [LY]
LY: the box length in a0 for the periodic wrap (default: config.toml's box.ly)."""
import glob
import os
import re
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

if len(sys.argv) < 2:
    sys.exit(__doc__)
run = sys.argv[1]
files = sorted(glob.glob(os.path.join(run, "colloids", "colloids_*.vtu")))
if len(files) < 2:
    sys.exit(f"wall_motion.py: fewer than two colloids/*.vtu in {run}")
if len(sys.argv) > 2:
    ly = float(sys.argv[2])
else:
    text = open(os.path.join(run, "config.toml")).read()
    m = re.search(r"^\[box\][^\[]*?^ly\s*=\s*([0-9.eE+-]+)", text, re.M | re.S)
    if not m:
        sys.exit("wall_motion.py: no box.ly in config.toml; give LY")
    ly = float(m.group(1))


def load(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData())
    ids = vtk_to_numpy(g.GetPointData().GetArray("id"))
    state = vtk_to_numpy(g.GetPointData().GetArray("state"))  # 1: on a wall
    return {int(i): (pts[k, 0], pts[k, 1], int(state[k])) for k, i in enumerate(ids)}


prev = load(files[0])
for path in files[1:]:
    now = load(path)
    dy, dx = [], []
    for i, (x, y, s) in now.items():
        if s == 1 and i in prev and prev[i][2] == 1:
            d = y - prev[i][1]
            dy.append(abs(d - ly * round(d / ly)))
            dx.append(abs(x - prev[i][0]))
    step = re.search(r"_(\d+)\.vtu$", path).group(1).lstrip("0") or "0"
    if dy:
        print(f"step {step}: {len(dy)} discs on a wall in both steps, mean |dy| {np.mean(dy):.3f} a0, "
              f"largest |dy| {max(dy):.3f} a0, largest |dx| {max(dx):.2e} a0")
    prev = now
