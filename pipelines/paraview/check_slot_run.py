"""Opens a 3-D slot run's field series in ParaView (pvpython) and checks it.

Usage: pvpython check_slot_run.py RUN_DIR LX LY LZ

Checks that fields.pvd loads as a time series of one time per file, that
every file is 3-D image data of LX x LY x LZ cells with the documented cell
arrays (velocity with three components, speed, density, temperature), that
the density averages to the config's solvent.density within 2 % and the
temperature to kT within 3 %, and that the flow goes along +y.
With CLOGSIM_SPHERES=N, spheres.pvd must load at the same times with N
points inside the slot, each with radius, velocity (3 components), force,
state (0, 1 or 2), cluster_id and id; the density is then averaged over the cells farther
than 3 a0 from every sphere and compared with solvent.density V / (V - N v),
v the volume of a shell of the repulsion's reach 2^(1/24) sigma_cs (the
default 1.3 a0): the solvent kept out of the shells is found elsewhere.
Exits 1 with a message on the first failure.
"""
import math
import os
import sys

from paraview.simple import OpenDataFile, UpdatePipeline  # noqa: E402
from paraview import servermanager  # noqa: E402


def fail(msg):
    print("check_slot_run: " + msg, file=sys.stderr)
    sys.exit(1)


def clear_of(cell, lx, ly, centres, period):
    """Whether the centre of fixed cell `cell` lies farther than 3 a0 from every sphere centre (periodic in y)."""
    x, y, z = cell % lx + 0.5, (cell // lx) % ly + 0.5, cell // (lx * ly) + 0.5
    for cx, cy, cz in centres:
        dy = abs(y - cy)
        dy = min(dy, period - dy)
        if (x - cx) ** 2 + dy ** 2 + (z - cz) ** 2 < 9.0:
            return False
    return True


def check_spheres(run, times, count, box):
    """The sphere series: same times as the fields, `count` points inside the box, the documented arrays."""
    pvd = os.path.join(run, "spheres.pvd")
    if not os.path.exists(pvd):
        fail("no spheres.pvd in " + run)
    reader = OpenDataFile(pvd)
    if list(reader.TimestepValues) != times:
        fail("spheres.pvd has times %s, fields.pvd %s" % (list(reader.TimestepValues), times))
    centres = {}
    for t in times:
        UpdatePipeline(time=t, proxy=reader)
        data = servermanager.Fetch(reader)
        if data.GetNumberOfPoints() != count:
            fail("time %g: %d spheres, expected %d" % (t, data.GetNumberOfPoints(), count))
        pd = data.GetPointData()
        for name, comps in (("radius", 1), ("velocity", 3), ("force", 3), ("state", 1), ("cluster_id", 1), ("id", 1)):
            a = pd.GetArray(name)
            if a is None or a.GetNumberOfComponents() != comps:
                fail("time %g: no point array %s with %d components" % (t, name, comps))
        pts = [data.GetPoint(i) for i in range(count)]
        for p in pts:
            if not all(0.0 <= p[k] <= box[k] for k in range(3)):
                fail("time %g: sphere at %s lies outside the slot %s" % (t, p, box))
        if any(pd.GetArray("state").GetValue(i) not in (0, 1, 2) for i in range(count)):
            fail("time %g: a sphere state is not 0, 1 or 2" % t)
        centres[t] = pts
    print("check_slot_run: spheres.pvd: %d times, %d spheres each" % (len(times), count))
    return centres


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
    spheres = int(os.environ.get("CLOGSIM_SPHERES", "0"))
    centres = check_spheres(run, times, spheres, (lx, ly, lz)) if spheres else {}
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
        far = [i for i in range(n) if clear_of(i, lx, ly, centres.get(t, []), ly)]
        if not far:
            fail("time %g: no cell lies 3 a0 clear of the spheres" % t)
        rho = sum(cd.GetArray("density").GetValue(i) for i in far) / len(far)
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
    shell = 4.0 / 3.0 * math.pi * (2.0 ** (1.0 / 24.0) * 1.3) ** 3
    volume = lx * ly * lz
    return density * (volume - spheres * shell) / volume


if __name__ == "__main__":
    rho = main()
    want = float(os.environ.get("CLOGSIM_DENSITY", "10"))
    if abs(rho / want - 1.0) > 0.02:
        fail("mean density %g, expected %g within 2 %%" % (rho, want))
