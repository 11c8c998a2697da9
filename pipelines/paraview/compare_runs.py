"""Checks that two clogsim run folders hold the same VTK series, as ParaView reads them.

    pvpython pipelines/paraview/compare_runs.py RUN_A RUN_B

For every .pvd of RUN_A: RUN_B has it; both open with ParaView's PVD reader
with the same time steps; at every step the datasets have the same numbers
of points and cells and the same arrays (point, cell and field data), whose
values are equal. Used on a one-rank and a multi-rank MPI run of the same
config (tests/CMakeLists.txt). Exits 0 when all holds, 1 with one line per
difference otherwise.
"""
import glob
import os
import sys

from paraview import servermanager
from paraview.simple import PVDReader, UpdatePipeline
from vtkmodules.numpy_interface import dataset_adapter as dsa
import numpy as np


def steps_of(path):
    reader = PVDReader(FileName=path)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    out = []
    for t in times:
        UpdatePipeline(time=t, proxy=reader)
        data = servermanager.Fetch(reader)
        out.append((t, data))
    return out


def arrays(data):
    d = dsa.WrapDataObject(data)
    found = {}
    for kind, attrs in (("point", d.PointData), ("cell", d.CellData)):
        for name in attrs.keys():
            found[(kind, name)] = np.asarray(attrs[name])
    fd = data.GetFieldData()
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(i)
        if a is not None and hasattr(a, "GetNumberOfTuples") and a.IsNumeric():
            found[("field", a.GetName())] = np.array([a.GetTuple(j) for j in range(a.GetNumberOfTuples())])
    return found


def main(a_dir, b_dir):
    problems = []
    series = sorted(glob.glob(os.path.join(a_dir, "*.pvd")))
    if not series:
        problems.append(f"{a_dir}: no .pvd series")
    compared = 0
    for pvd in series:
        name = os.path.basename(pvd)
        other = os.path.join(b_dir, name)
        if not os.path.exists(other):
            problems.append(f"{name}: missing in {b_dir}")
            continue
        a, b = steps_of(pvd), steps_of(other)
        if [t for t, _ in a] != [t for t, _ in b]:
            problems.append(f"{name}: time steps {[t for t, _ in a]} and {[t for t, _ in b]}")
            continue
        for (t, da), (_, db) in zip(a, b):
            if (da.GetNumberOfPoints(), da.GetNumberOfCells()) != (db.GetNumberOfPoints(), db.GetNumberOfCells()):
                problems.append(f"{name} t={t}: {da.GetNumberOfPoints()}/{da.GetNumberOfCells()} points/cells "
                                f"and {db.GetNumberOfPoints()}/{db.GetNumberOfCells()}")
                continue
            xa, xb = arrays(da), arrays(db)
            if set(xa) != set(xb):
                problems.append(f"{name} t={t}: arrays {sorted(xa)} and {sorted(xb)}")
                continue
            for key in xa:
                if xa[key].shape != xb[key].shape or not np.array_equal(xa[key], xb[key], equal_nan=True):
                    problems.append(f"{name} t={t}: {key[0]} array {key[1]} differs")
            compared += 1
    for p in problems:
        print(p)
    if not problems:
        print(f"compare_runs: {len(series)} series, {compared} datasets, every count and value equal")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
