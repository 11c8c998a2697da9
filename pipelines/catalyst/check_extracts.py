"""Checks the extracts of pipelines/catalyst/extracts.py against the run's own series.

    pvpython pipelines/catalyst/check_extracts.py RUN_DIR --steps 100,200 [--absent 50,150]

For every step of --steps, RUN_DIR/catalyst/extracts/ must hold the three
extracts, and they must agree with the VTK series of the same step:
  * colloids_<step>.pvtu: every disc and every array of colloids/ (the series
    stores float32 where the extract has the state's float64);
  * speed_slice_<step>.pvti: the row floor(Ly/2) of cells of fields/, with
    their speed, velocity, density, temperature and vorticity (needs
    output.catalyst_interval = output.vtk_interval, so that both average the
    same samples);
  * deposit_contour_<step>.pvtp: the iso-line occupancy = 0.5 of deposits/,
    recomputed here with VTK's own filters: same points.
Steps of --absent must have no extract (the script's own frequency).
With --saved-state, the run also ran tests/data/catalyst_saved_state.py (what
ParaView's File > Save Catalyst State wrote for a Calculator |velocity_Y| on
the run's fields.pvd): its catalyst/saved_state/vy_abs_<step>.pvti must hold
|velocity_y| of the fields series at every step of --steps.
Prints one line per check and exits 1 on the first failure.
"""
import argparse
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkCellDataToPointData, vtkContourFilter
from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLPImageDataReader, vtkXMLPPolyDataReader,
                                 vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader)


def fail(message):
    print("check_extracts.py: FAIL: " + message)
    sys.stdout.flush()
    os._exit(1)


def read(reader_type, path):
    if not os.path.exists(path):
        fail("missing " + path)
    reader = reader_type()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None:
        fail("cannot read " + path)
    return data



def read_fields(run, step):
    """The run's field file of `step`: a .vti, or the .pvti of an MPI run's pieces."""
    stem = os.path.join(run, "fields", "fields_%012d" % step)
    if os.path.exists(stem + ".pvti"):
        return read(vtkXMLPImageDataReader, stem + ".pvti")
    return read(vtkXMLImageDataReader, stem + ".vti")


def close(a, b, rel):
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


def compare_arrays(what, extract, series, names, rel):
    for name in names:
        e, s = extract.GetArray(name), series.GetArray(name)
        if e is None or s is None:
            fail("%s: array %s missing (extract %s, series %s)" % (what, name, e is not None, s is not None))
        if e.GetNumberOfTuples() != s.GetNumberOfTuples() or e.GetNumberOfComponents() != s.GetNumberOfComponents():
            fail("%s: array %s has %d x %d values, the series %d x %d" % (
                what, name, e.GetNumberOfTuples(), e.GetNumberOfComponents(), s.GetNumberOfTuples(),
                s.GetNumberOfComponents()))
        for i in range(e.GetNumberOfTuples()):
            for c in range(e.GetNumberOfComponents()):
                if not close(e.GetComponent(i, c), s.GetComponent(i, c), rel):
                    fail("%s: %s[%d][%d] = %r, the series %r" % (what, name, i, c, e.GetComponent(i, c),
                                                                  s.GetComponent(i, c)))


def check_colloids(run, step):
    extract = read(vtkXMLPUnstructuredGridReader, os.path.join(run, "catalyst", "extracts",
                                                              "colloids_%012d.pvtu" % step))
    series = read(vtkXMLUnstructuredGridReader, os.path.join(run, "colloids", "colloids_%012d.vtu" % step))
    n = series.GetNumberOfPoints()
    if extract.GetNumberOfPoints() != n or extract.GetNumberOfCells() != n:
        fail("colloids %d: %d points, %d cells; the series %d discs" % (step, extract.GetNumberOfPoints(),
                                                                       extract.GetNumberOfCells(), n))
    for i in range(n):
        if any(not close(a, b, 1e-12) for a, b in zip(extract.GetPoint(i), series.GetPoint(i))):
            fail("colloids %d: disc %d at %r, the series %r" % (step, i, extract.GetPoint(i), series.GetPoint(i)))
    names = ["radius", "velocity", "force", "state", "cluster_id", "attach_time", "id"]
    compare_arrays("colloids %d" % step, extract.GetPointData(), series.GetPointData(), names, 1e-6)
    got = extract.GetFieldData().GetArray("Step")
    if got is None or int(got.GetValue(0)) != step:
        fail("colloids %d: field data Step is %r" % (step, got.GetValue(0) if got else None))
    print("colloids %d: %d discs, %d arrays as in the series" % (step, n, len(names)))


def check_slice(run, step):
    cut = read(vtkXMLPImageDataReader, os.path.join(run, "catalyst", "extracts", "speed_slice_%012d.pvti" % step))
    fields = read_fields(run, step)
    dims = fields.GetDimensions()
    lx, ly = dims[0] - 1, dims[1] - 1
    row = ly // 2
    extent = list(cut.GetExtent())
    if extent != [0, lx, row, row + 1, 0, 0] or cut.GetNumberOfCells() != lx:
        fail("speed slice %d: extent %r (%d cells), not the row %d of %d cells" % (
            step, extent, cut.GetNumberOfCells(), row, lx))
    names = ["speed", "velocity", "density", "temperature", "vorticity"]
    for k in range(cut.GetNumberOfCells()):
        i = k
        for name in names:
            e, s = cut.GetCellData().GetArray(name), fields.GetCellData().GetArray(name)
            if e is None or s is None:
                fail("speed slice %d: array %s missing" % (step, name))
            for c in range(s.GetNumberOfComponents()):
                a, b = e.GetComponent(k, c), s.GetComponent(i + lx * row, c)
                if not close(a, b, 2e-6):  # the series is float32
                    fail("speed slice %d: %s of cell (%d, %d) = %r, the series %r" % (step, name, i, row, a, b))
    print("speed slice %d: the %d cells of row %d, %d arrays as in the series" % (step, lx, row, len(names)))


def check_contour(run, step):
    outline = read(vtkXMLPPolyDataReader, os.path.join(run, "catalyst", "extracts",
                                                       "deposit_contour_%012d.pvtp" % step))
    deposits = read(vtkXMLImageDataReader, os.path.join(run, "deposits", "deposits_%012d.vti" % step))
    points = vtkCellDataToPointData()
    points.SetInputData(deposits)
    contour = vtkContourFilter()
    contour.SetInputConnection(points.GetOutputPort())
    contour.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "occupancy")
    contour.SetValue(0, 0.5)
    contour.Update()
    expected = contour.GetOutput()
    n = expected.GetNumberOfPoints()
    if outline.GetNumberOfPoints() != n:
        fail("deposit contour %d: %d points, VTK's contour of the series %d" % (step, outline.GetNumberOfPoints(), n))
    if n:
        if outline.GetPointData().GetArray("occupancy") is None:
            fail("deposit contour %d: no point array occupancy" % step)
        bounds = [round(v, 4) for v in outline.GetBounds()]
        want = [round(v, 4) for v in expected.GetBounds()]
        if bounds != want:
            fail("deposit contour %d: bounds %r, the series' %r" % (step, bounds, want))
    print("deposit contour %d: %d points, as VTK's contour of the series" % (step, n))
    return n


def check_saved_state(run, step):
    state = read(vtkXMLPImageDataReader, os.path.join(run, "catalyst", "saved_state", "vy_abs_%06d.pvti" % step))
    fields = read_fields(run, step)
    got, velocity = state.GetCellData().GetArray("vy_abs"), fields.GetCellData().GetArray("velocity")
    if got is None or got.GetNumberOfTuples() != velocity.GetNumberOfTuples():
        fail("saved state %d: no vy_abs over the %d cells" % (step, velocity.GetNumberOfTuples()))
    for i in range(velocity.GetNumberOfTuples()):
        if not close(got.GetValue(i), abs(velocity.GetComponent(i, 1)), 2e-6):
            fail("saved state %d: vy_abs[%d] = %r, |velocity_y| of the series %r" % (
                step, i, got.GetValue(i), abs(velocity.GetComponent(i, 1))))
    print("saved state %d: vy_abs = |velocity_y| of the series in all %d cells" % (step, got.GetNumberOfTuples()))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--steps", required=True, help="comma-separated steps that must have extracts")
    ap.add_argument("--absent", default="", help="comma-separated steps that must have none")
    ap.add_argument("--need-contour", action="store_true", help="fail if every contour is empty")
    ap.add_argument("--saved-state", action="store_true", help="also check tests/data/catalyst_saved_state.py's output")
    args = ap.parse_args()
    folder = os.path.join(args.run_dir, "catalyst", "extracts")
    contour_points = 0
    for step in [int(s) for s in args.steps.split(",") if s]:
        check_colloids(args.run_dir, step)
        check_slice(args.run_dir, step)
        contour_points += check_contour(args.run_dir, step)
        if args.saved_state:
            check_saved_state(args.run_dir, step)
    for step in [int(s) for s in args.absent.split(",") if s]:
        stray = [f for f in os.listdir(folder) if ("_%012d." % step) in f]
        if stray:
            fail("step %d has extracts %r, its trigger should have skipped it" % (step, stray))
        print("step %d: no extracts, as the script's frequency says" % step)
    if args.need_contour and contour_points == 0:
        fail("every deposit contour is empty: nothing to compare")
    print("check_extracts.py: OK")
    return 0


if __name__ == "__main__":
    rc = main()
    sys.stdout.flush()
    os._exit(rc)
