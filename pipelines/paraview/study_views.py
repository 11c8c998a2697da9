"""The standard views of a clogsim run with colloids, for ParaView.

    pvpython pipelines/paraview/study_views.py RUN_DIR                  # interactive (needs X)
    xvfb-run -a pvbatch pipelines/paraview/study_views.py RUN_DIR --save OUT_DIR   # screenshots, no X

Builds three views of RUN_DIR:
  * flow: the solvent speed of fields.pvd with the discs of colloids.pvd drawn
    at their true size (2-D circle glyphs scaled by the `radius` array, i.e.
    diameter = 2 radius) and coloured by `state` (0 free, 1 on a wall, 2 in a
    deposit);
  * deposits: the `occupancy` of deposits.pvd (deposited area per cell);
  * k/k0: `k_over_k0` of timeseries.csv against `time_h` (physical hours)
    when the run is calibrated, else against `time` (t0).
With --save, each view of the last time step goes to OUT_DIR as
flow_colloids.png, deposits.png and k_over_k0.png.
"""
import argparse
import math
import os
import sys
import tempfile

from paraview.simple import (ColorBy, CreateView, CSVReader, GetAnimationScene, GetColorTransferFunction,
                             GetScalarBar, Glyph, PVDReader, Render, ResetCamera, SaveScreenshot, Show)


def cell_map(run_dir, series, array, preset, title):
    """A 2-D render view of one cell array of RUN_DIR/<series>.pvd, with its scalar bar."""
    reader = PVDReader(registrationName=series, FileName=os.path.join(run_dir, series + ".pvd"))
    view = CreateView("RenderView")
    view.InteractionMode = "2D"
    view.OrientationAxesVisibility = 0
    shown = Show(reader, view)
    shown.SetRepresentationType("Surface")
    ColorBy(shown, ("CELLS", array))
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(preset, True)
    shown.SetScalarBarVisibility(view, True)
    GetScalarBar(lut, view).Title = title
    return view, lut


def flow_view(run_dir):
    view, _ = cell_map(run_dir, "fields", "speed", "Viridis (matplotlib)", "speed (a0/t0)")
    discs = PVDReader(registrationName="colloids", FileName=os.path.join(run_dir, "colloids.pvd"))
    circles = Glyph(registrationName="discs", Input=discs, GlyphType="2D Glyph")
    circles.GlyphType.GlyphType = "Circle"
    circles.GlyphType.Filled = 1
    circles.ScaleArray = ["POINTS", "radius"]
    circles.ScaleFactor = 2.0  # the unit circle glyph has diameter 1
    circles.GlyphMode = "All Points"
    circles.OrientationArray = ["POINTS", "No orientation array"]
    disc_shown = Show(circles, view)
    ColorBy(disc_shown, ("POINTS", "state"))
    state = GetColorTransferFunction("state")
    state.InterpretValuesAsCategories = 1
    state.Annotations = ["0", "free", "1", "on a wall", "2", "in a deposit"]
    state.IndexedColors = [1.0, 1.0, 1.0, 1.0, 0.55, 0.0, 0.9, 0.15, 0.6]
    disc_shown.SetScalarBarVisibility(view, True)
    ResetCamera(view)
    return view


def deposit_view(run_dir):
    view, lut = cell_map(run_dir, "deposits", "occupancy", "Oranges", "deposited area fraction")
    lut.InvertTransferFunction()  # empty capillary pale, deposits dark
    lut.RescaleTransferFunction(0.0, 1.0)
    ResetCamera(view)
    return view


def k_view(run_dir):
    # ParaView's CSV reader knows no comment lines: read a copy without the '#' header.
    plain = os.path.join(tempfile.mkdtemp(prefix="clogsim-views-"), "timeseries.csv")
    with open(os.path.join(run_dir, "timeseries.csv")) as src:
        lines = [line for line in src if not line.startswith("#")]
    with open(plain, "w") as dst:
        dst.writelines(lines)
    header = lines[0].strip().split(",")
    last = lines[-1].strip().split(",")
    calibrated = "time_h" in header and not math.isnan(float(last[header.index("time_h")]))
    table = CSVReader(registrationName="timeseries", FileName=[plain])
    view = CreateView("XYChartView")
    line = Show(table, view)
    line.UseIndexForXAxis = 0
    line.XArrayName = "time_h" if calibrated else "time"
    line.SeriesVisibility = ["k_over_k0"]
    view.LeftAxisTitle = "k/k0"
    view.BottomAxisTitle = "time (h)" if calibrated else "time (t0)"
    return view


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--save", metavar="OUT_DIR", help="write the three views of the last time step here")
    args = ap.parse_args()
    for name in ("fields.pvd", "colloids.pvd", "deposits.pvd", "timeseries.csv"):
        if not os.path.exists(os.path.join(args.run_dir, name)):
            print(f"study_views.py: {args.run_dir} has no {name} (a run with colloids and VTK output is needed)",
                  file=sys.stderr)
            return 2
    flow = flow_view(args.run_dir)
    deposits = deposit_view(args.run_dir)
    k = k_view(args.run_dir)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = scene.EndTime
    if not args.save:
        for v in (flow, deposits, k):
            Render(v)
        return 0
    os.makedirs(args.save, exist_ok=True)
    for view, name, size in ((flow, "flow_colloids.png", [600, 1400]), (deposits, "deposits.png", [600, 1400]),
                             (k, "k_over_k0.png", [1200, 700])):
        png = os.path.join(args.save, name)
        SaveScreenshot(png, view, ImageResolution=size)
        if not os.path.exists(png) or not os.path.getsize(png):
            return 1
    return 0


if __name__ == "__main__":
    rc = main()
    sys.stdout.flush()
    os._exit(rc)  # see flow_view.py: ParaView 5.11's GLX teardown under xvfb-run fails after the work is done
