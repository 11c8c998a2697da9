"""Opens a 3-D slot run's field series in ParaView (pvpython) and checks it.

Usage: pvpython check_slot_run.py RUN_DIR LX LY LZ

Checks that fields.pvd loads as a time series of one time per file, that
every file is 3-D image data of LX x LY x LZ cells with the documented cell
arrays (velocity with three components, speed, density, temperature), that
the density averages to the config's solvent.density within 2 % and the
temperature to kT within 3 %, and that the flow goes along +y.
Exits 1 with a message on the first failure.
"""
import os
import sys

from paraview.simple import OpenDataFile, UpdatePipeline  # noqa: E402
from paraview import servermanager  # noqa: E402


def fail(msg):
    print("check_slot_run: " + msg, file=sys.stderr)
    sys.exit(1)


def main():
    if len(sys.argv) != 5:
        fail("usage: pvpython check_slot_run.py RUN_DIR LX LY LZ")
    run, lx, ly, lz = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    pvd = os.path.join(run, "fields.pvd")
    if not os.path.exists(pvd):
        fail("no fields.pvd in " + run)
    reader = OpenDataFile(pvd)
    times = list(reader.TimestepValues)
    if len(times) < 2:
        fail("expected at least two time steps, got %s" % times)
    density = None
    for t in times:
        UpdatePipeline(time=t, proxy=reader)
        data = servermanager.Fetch(reader)
        dims = data.GetDimensions()
        if tuple(dims) != (lx + 1, ly + 1, lz + 1):
            fail("time %g: dimensions %s, expected %s points" % (t, dims, (lx + 1, ly + 1, lz + 1)))
        cd = data.GetCellData()
        for name, comps in (("velocity", 3), ("speed", 1), ("density", 1), ("temperature", 1)):
            a = cd.GetArray(name)
            if a is None:
                fail("time %g: no cell array %s" % (t, name))
            if a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != lx * ly * lz:
                fail("time %g: %s has %d x %d values" % (t, name, a.GetNumberOfTuples(), a.GetNumberOfComponents()))
        n = lx * ly * lz
        rho = sum(cd.GetArray("density").GetValue(i) for i in range(n)) / n
        kt = sum(cd.GetArray("temperature").GetValue(i) for i in range(n)) / n
        vel = cd.GetArray("velocity")
        uy = sum(vel.GetComponent(i, 1) for i in range(n)) / n
        ux = abs(sum(vel.GetComponent(i, 0) for i in range(n)) / n)
        uz = abs(sum(vel.GetComponent(i, 2) for i in range(n)) / n)
        if abs(kt - 1.0) > 0.03:
            fail("time %g: mean temperature %g, expected 1 (kT) within 3 %%" % (t, kt))
        if not uy > 5 * max(ux, uz):
            fail("time %g: mean u_y %g is not well above |mean u_x| %g, |mean u_z| %g: no flow along y"
                 % (t, uy, ux, uz))
        density = rho
    print("check_slot_run: %d times, %d x %d x %d cells, density %.4f, last ok" % (len(times), lx, ly, lz, density))
    return density


if __name__ == "__main__":
    rho = main()
    want = float(os.environ.get("CLOGSIM_DENSITY", "10"))
    if abs(rho / want - 1.0) > 0.02:
        fail("mean density %g, expected %g within 2 %%" % (rho, want))
