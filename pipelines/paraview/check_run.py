"""Checks that ParaView opens every VTK series of a clogsim run folder.

    pvpython pipelines/paraview/check_run.py RUN_DIR

The series the config asks for exist (fields.pvd when output.vtk_interval
> 0; with colloids also colloids.pvd and deposits.pvd). For every .pvd in
RUN_DIR: it opens with ParaView's PVD reader; its TimestepValues are the
steps the run's config says were written (output.vtk_interval, 2 * ..., up
to run.steps) times solvent.dt; every time step has the documented arrays
with the documented component counts (SERIES below), the TimeValue and Step
field data of that step, and the geometry of its kind: image series
(fields, deposits) Lx x Ly cells with the bounds of the box; the colloid
series one VTK_VERTEX cell per point, the same number of discs at every
step, all inside the box at z = 0, states 0, 1 or 2; and the reader reports
no error or warning. Exits 0 when all holds, 1 with one line per problem
otherwise.
"""
import glob
import math
import os
import sys
import tomllib
import traceback

from paraview import servermanager
from paraview.simple import PVDReader, UpdatePipeline
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

# The documented content of each series: cell or point arrays and field
# arrays with their component counts (see src/vtkio/VtkFieldWriter.h,
# VtkColloidWriter.h, VtkDepositWriter.h and the README).
RUN_FIELDS = {"TimeValue": 1, "Step": 1, "PhysicalTime": 1, "Program": 1, "Config": 1, "Units": 1}
SERIES = {
    "fields.pvd": {
        "interval_key": "vtk_interval",
        "kind": "image",
        "cell": {"velocity": 3, "speed": 1, "density": 1, "temperature": 1, "vorticity": 1},
        "field": {**RUN_FIELDS, "Samples": 1},
    },
    "colloids.pvd": {
        "interval_key": "vtk_interval",
        "kind": "points",
        "point": {"radius": 1, "velocity": 3, "force": 3, "state": 1, "cluster_id": 1, "attach_time": 1,
                  "id": 1},
        "field": RUN_FIELDS,
    },
    "deposits.pvd": {
        "interval_key": "vtk_interval",
        "kind": "image",
        "cell": {"occupancy": 1, "colloid_occupancy": 1},
        "field": RUN_FIELDS,
    },
}
VTK_VERTEX = 1


def check_arrays(where, kind, attributes, documented, tuples, problems):
    for arr, ncomp in documented.items():
        a = attributes.GetAbstractArray(arr)
        if a is None:
            problems.append(f"{where}: no {kind} array '{arr}'")
        elif a.GetNumberOfComponents() != ncomp or a.GetNumberOfTuples() != tuples:
            problems.append(f"{where}: {kind} array '{arr}' has {a.GetNumberOfComponents()} components "
                            f"x {a.GetNumberOfTuples()} tuples, documented {ncomp} x {tuples}")
    extra = {attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays())} - set(documented)
    if extra:
        problems.append(f"{where}: undocumented {kind} arrays {sorted(extra)}")


def check_image(where, data, spec, lx, ly, problems):
    if data is None or data.GetNumberOfCells() != lx * ly:
        problems.append(f"{where}: expected {lx * ly} cells")
        return
    bounds = data.GetBounds()
    if any(not math.isclose(a, b, abs_tol=1e-9) for a, b in zip(bounds, (0, lx, 0, ly, 0, 0))):
        problems.append(f"{where}: bounds {bounds} are not the box (0, {lx}, 0, {ly}, 0, 0)")
    check_arrays(where, "cell", data.GetCellData(), spec["cell"], lx * ly, problems)


def check_points(where, data, spec, lx, ly, discs, problems):
    n = data.GetNumberOfPoints() if data is not None else 0
    if n == 0 or (discs is not None and n != discs):
        problems.append(f"{where}: {n} points, expected {discs if discs is not None else 'some'} discs")
        return
    if data.GetNumberOfCells() != n or any(data.GetCellType(i) != VTK_VERTEX for i in range(n)):
        problems.append(f"{where}: expected one VTK_VERTEX cell per point")
    x0, x1, y0, y1, z0, z1 = data.GetBounds()
    if x0 < 0 or x1 > lx or y0 < 0 or y1 > ly or z0 != 0 or z1 != 0:
        problems.append(f"{where}: points outside the box (0, {lx}, 0, {ly}, 0, 0): {data.GetBounds()}")
    pd = data.GetPointData()
    check_arrays(where, "point", pd, spec["point"], n, problems)
    st = pd.GetArray("state")
    if st is not None and any(int(st.GetValue(i)) not in (0, 1, 2) for i in range(st.GetNumberOfTuples())):
        problems.append(f"{where}: a state outside 0 (free), 1 (on a wall), 2 (in a deposit)")


def say(text):
    # pvpython routes sys.stdout/stderr through vtkOutputWindow, which this
    # script captures to see the reader's errors: write to the descriptor.
    os.write(1, (text + "\n").encode())


def main(run_dir):
    # Catch every error and warning VTK or ParaView report, instead of printing them.
    log = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(log)
    problems = []
    with open(os.path.join(run_dir, "config.toml"), "rb") as f:
        cfg = tomllib.load(f)
    lx, ly = cfg["box"]["lx"], cfg["box"]["ly"]
    dt, steps = cfg["solvent"]["dt"], cfg["run"]["steps"]
    pvds = sorted(glob.glob(os.path.join(run_dir, "*.pvd")))
    if not pvds:
        problems.append(f"{run_dir}: no .pvd file")
    col = cfg.get("colloids", {})
    colloids_on = col.get("count", 0) > 0 or col.get("area_fraction", 0.0) > 0.0
    discs = col["count"] if col.get("count", 0) > 0 else None  # else from area_fraction: not recomputed here
    expected = []
    if cfg["output"]["vtk_interval"] > 0:
        expected.append("fields.pvd")
        if colloids_on:
            expected += ["colloids.pvd", "deposits.pvd"]
    for name in expected:
        if not os.path.exists(os.path.join(run_dir, name)):
            problems.append(f"{name}: missing (the config asks for this series)")
    for pvd in pvds:
        name = os.path.basename(pvd)
        spec = SERIES.get(name)
        if spec is None:
            problems.append(f"{name}: not a documented series")
            continue
        interval = cfg["output"][spec["interval_key"]]
        want_steps = list(range(interval, steps + 1, interval))
        reader = PVDReader(FileName=pvd)
        reader.UpdatePipelineInformation()
        times = list(reader.TimestepValues) if reader.TimestepValues else []
        if isinstance(reader.TimestepValues, float):
            times = [reader.TimestepValues]
        want_times = [s * dt for s in want_steps]
        if len(times) != len(want_times) or any(not math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)
                                                 for a, b in zip(times, want_times)):
            problems.append(f"{name}: TimestepValues {times} != steps {want_steps} * dt {dt}")
        for step, t in zip(want_steps, times):
            UpdatePipeline(time=t, proxy=reader)
            data = servermanager.Fetch(reader)
            where = f"{name} t={t:g}"
            if spec["kind"] == "image":
                check_image(where, data, spec, lx, ly, problems)
            else:
                check_points(where, data, spec, lx, ly, discs, problems)
            if data is None:
                continue
            fd = data.GetFieldData()
            for arr, ncomp in spec["field"].items():
                a = fd.GetAbstractArray(arr)
                if a is None or a.GetNumberOfComponents() != ncomp:
                    problems.append(f"{where}: no field array '{arr}' with {ncomp} component(s)")
            tv = fd.GetArray("TimeValue")
            if tv is not None and not math.isclose(tv.GetValue(0), t, rel_tol=1e-12, abs_tol=1e-12):
                problems.append(f"{where}: TimeValue {tv.GetValue(0)} differs from the .pvd time")
            st = fd.GetArray("Step")
            if st is not None and int(st.GetValue(0)) != step:
                problems.append(f"{where}: Step {int(st.GetValue(0))}, expected {step}")
        kind = "cell" if spec["kind"] == "image" else "point"
        say(f"check_run: {name}: {len(times)} time steps, {len(spec[kind])} {kind} arrays checked")
    reported = log.GetOutput().strip()
    if reported:
        problems.append("the reader reported: " + " | ".join(reported.splitlines()[:5]))
    for p in problems:
        say("check_run: FAIL: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    try:
        rc = main(sys.argv[1])
    except Exception:  # noqa: BLE001 - any failure is a failed check, reported on stderr
        os.write(2, traceback.format_exc().encode())
        rc = 1
    sys.exit(rc)
