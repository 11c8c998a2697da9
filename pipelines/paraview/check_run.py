"""Checks that ParaView opens every VTK series of a clogsim run folder.

    pvpython pipelines/paraview/check_run.py RUN_DIR

For every .pvd in RUN_DIR: it opens with ParaView's PVD reader; its
TimestepValues are the steps the run's config says were written
(output.vtk_interval, 2 * ..., up to run.steps) times solvent.dt; every
time step has the documented arrays with the documented component counts
(SERIES below), the TimeValue and Step field data of that step, and the
bounds of the box; and the reader reports no error or warning. Exits 0 when
all holds, 1 with one line per problem otherwise.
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

# The documented content of each series: cell arrays and field arrays with
# their component counts (see src/vtkio/VtkFieldWriter.h and the README).
SERIES = {
    "fields.pvd": {
        "interval_key": "vtk_interval",
        "cell": {"velocity": 3, "speed": 1, "density": 1, "temperature": 1, "vorticity": 1},
        "field": {"TimeValue": 1, "Step": 1, "PhysicalTime": 1, "Samples": 1,
                  "Program": 1, "Config": 1, "Units": 1},
    },
}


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
            if data is None or data.GetNumberOfCells() != lx * ly:
                problems.append(f"{where}: expected {lx * ly} cells")
                continue
            bounds = data.GetBounds()
            if any(not math.isclose(a, b, abs_tol=1e-9) for a, b in zip(bounds, (0, lx, 0, ly, 0, 0))):
                problems.append(f"{where}: bounds {bounds} are not the box (0, {lx}, 0, {ly}, 0, 0)")
            cd = data.GetCellData()
            for arr, ncomp in spec["cell"].items():
                a = cd.GetAbstractArray(arr)
                if a is None:
                    problems.append(f"{where}: no cell array '{arr}'")
                elif a.GetNumberOfComponents() != ncomp or a.GetNumberOfTuples() != lx * ly:
                    problems.append(f"{where}: cell array '{arr}' has {a.GetNumberOfComponents()} components "
                                    f"x {a.GetNumberOfTuples()} tuples, documented {ncomp} x {lx * ly}")
            extra = {cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())} - set(spec["cell"])
            if extra:
                problems.append(f"{where}: undocumented cell arrays {sorted(extra)}")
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
        say(f"check_run: {name}: {len(times)} time steps, {len(spec['cell'])} cell arrays checked")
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
