"""Checks Catalyst Live from the viewer's side, as the ParaView GUI connects.

    pvpython pipelines/catalyst/live_check.py --port 22222 [--channels fields,colloids,deposits] [--timeout 120]
    clogsim run ... --catalyst pipelines/catalyst/live.py      # (CLOGSIM_LIVE_URL=localhost:22222)

Listens on --port like Catalyst > Connect, waits for the running simulation
to publish its channels, extracts each of --channels (what clicking the eye
in the Pipeline Browser does), and checks the data that arrives: the fields
and deposits as image data of cells with their arrays, the colloids as
points with theirs, and that a later step arrives too (the view follows the
run). Prints one line per channel; exits 0 when all arrived, 1 otherwise.
"""
import argparse
import os
import sys
import time

from paraview import live, servermanager  # noqa: F401  (live first: it sets up paraview.simple)

EXPECTED = {
    "fields": ("CELLS", ["velocity", "speed", "density", "temperature", "vorticity"]),
    "colloids": ("POINTS", ["radius", "velocity", "force", "state", "cluster_id", "attach_time", "id"]),
    "deposits": ("CELLS", ["occupancy", "colloid_occupancy"]),
}


def fail(message):
    print("live_check.py: FAIL: " + message)
    sys.stdout.flush()
    os._exit(1)


def step_of(data):
    a = data.GetFieldData().GetArray("Step")
    return int(a.GetValue(0)) if a is not None and a.GetNumberOfTuples() else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--port", type=int, default=22222)
    ap.add_argument("--channels", default="fields,colloids,deposits")
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds to wait for the simulation")
    args = ap.parse_args()
    channels = [c for c in args.channels.split(",") if c]
    link = live.ConnectToCatalyst("localhost", args.port)
    print("live_check.py: listening on port %d" % args.port)
    sys.stdout.flush()
    deadline = time.time() + args.timeout
    insitu = link.GetInsituProxyManager()
    while time.time() < deadline and any(insitu.GetProxy("sources", c) is None for c in channels):
        live.ProcessServerNotifications()
        time.sleep(0.05)
    missing = [c for c in channels if insitu.GetProxy("sources", c) is None]
    if missing:
        fail("the simulation did not publish %s within %g s" % (", ".join(missing), args.timeout))
    extracts = {c: live.ExtractCatalystData(link, c) for c in channels}
    first = {}
    for name, extract in extracts.items():
        association, arrays = EXPECTED.get(name, ("CELLS", []))
        data = None
        while time.time() < deadline:
            live.ProcessServerNotifications()
            extract.UpdatePipeline()
            data = servermanager.Fetch(extract)
            if data is not None and data.IsA("vtkDataSet") and data.GetNumberOfPoints() > 0:
                break
            time.sleep(0.05)
        if data is None or not data.IsA("vtkDataSet") or data.GetNumberOfPoints() == 0:
            fail("no data arrived for %s" % name)
        attributes = data.GetCellData() if association == "CELLS" else data.GetPointData()
        absent = [a for a in arrays if attributes.GetArray(a) is None]
        if absent:
            fail("%s arrived without %s" % (name, ", ".join(absent)))
        first[name] = step_of(data)
        what = ("%d x %d cells" % tuple(d - 1 for d in data.GetDimensions()[:2]) if data.IsA("vtkImageData")
                else "%d points" % data.GetNumberOfPoints())
        print("%s: %s with %s at step %s" % (name, what, ", ".join(arrays), first[name]))
        sys.stdout.flush()
    # The view follows the run: a later step arrives.
    name = channels[0]
    later = first[name]
    while time.time() < deadline and later == first[name]:
        live.ProcessServerNotifications()
        extracts[name].UpdatePipeline()
        data = servermanager.Fetch(extracts[name])
        later = step_of(data) if data is not None and data.IsA("vtkDataSet") else later
        time.sleep(0.05)
    if later == first[name]:
        fail("%s stayed at step %s" % (name, first[name]))
    print("%s: followed the run to step %s" % (name, later))
    print("live_check.py: OK")
    return 0


if __name__ == "__main__":
    rc = main()
    sys.stdout.flush()
    os._exit(rc)
