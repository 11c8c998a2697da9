"""The standard views of a clogsim run with colloids, for ParaView.

    pvpython pipelines/paraview/study_views.py RUN_DIR                  # interactive (needs X)
    xvfb-run -a -s "-screen 0 1920x1080x24 +extension GLX" pvbatch pipelines/paraview/study_views.py RUN_DIR \
        --save OUT_DIR [--size 1280x720]                                # screenshots

Builds three views of the last time step of RUN_DIR, drawn by the rules of
`clogsim render --view flow` (clogsim_style.py: the capillary horizontal,
flow left to right, legends beside the data):
  * flow: the solvent speed of fields.pvd, coloured from 0 to the 99th
    percentile of the cell speeds, with the discs of colloids.pvd at their
    true size (2-D circle glyphs scaled by the `radius` array) coloured by
    `state` (free, on the wall, in a deposit);
  * deposits: the `occupancy` of deposits.pvd (deposited area per cell),
    pale where empty, dark where deposited;
  * k/k0: `k_over_k0` of timeseries.csv against `time_h` (physical hours)
    when the run is calibrated, else against `time` (t0).
With --save, each view goes to OUT_DIR as flow_colloids.png, deposits.png
and k_over_k0.png, at --size (default 1280 x 720, as clogsim render).
"""
import argparse
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clogsim_style  # noqa: E402  (next to this script)
from paraview.simple import (CreateView, CSVReader, GetAnimationScene, PVDReader, Render,  # noqa: E402
                             SaveScreenshot, Show)


def read_series(run_dir, series):
    return PVDReader(registrationName=series, FileName=os.path.join(run_dir, series + ".pvd"))


def data_at(reader, time):
    reader.UpdatePipeline(time)
    return reader.GetClientSideObject().GetOutputDataObject(0)


def k_over_k0_at(run_dir, step):
    """k/k0 of the time-series row of `step`, or None (as clogsim render's annotation)."""
    try:
        with open(os.path.join(run_dir, "timeseries.csv")) as f:
            rows = [line.strip().split(",") for line in f if not line.startswith("#")]
        header = rows[0]
        for row in rows[1:]:
            if int(float(row[header.index("step")])) == step:
                k = float(row[header.index("k_over_k0")])
                return None if math.isnan(k) else k
    except (OSError, ValueError, IndexError):
        pass
    return None


def flow_view(run_dir, time, size):
    fields, discs = read_series(run_dir, "fields"), read_series(run_dir, "colloids")
    scene = clogsim_style.FlowScene(fields, discs, size[0], size[1])
    image = data_at(fields, time)
    dims = image.GetDimensions()
    step = int(clogsim_style.field_number(image, "Step", -1))
    physical = clogsim_style.field_number(image, "PhysicalTime")
    label = clogsim_style.time_label(time, physical / time if time > 0 and not math.isnan(physical) else 0.0)
    k = k_over_k0_at(run_dir, step)
    if k is not None:
        label += "   k/k0 = %.3f" % k
    scene.update(dims[0] - 1, dims[1] - 1, clogsim_style.speed_top(clogsim_style.cell_values(image, "speed")),
                 label + "   step %d" % step)
    return scene.view


def deposit_view(run_dir, time, size):
    deposits = read_series(run_dir, "deposits")
    scene = clogsim_style.FlowScene(deposits, None, size[0], size[1], array="occupancy",
                                    title="deposited", unit="area fraction", preset="Oranges")
    scene.lut.InvertTransferFunction()  # empty capillary pale, deposits dark
    image = data_at(deposits, time)
    dims = image.GetDimensions()
    physical = clogsim_style.field_number(image, "PhysicalTime")
    label = clogsim_style.time_label(time, physical / time if time > 0 and not math.isnan(physical) else 0.0)
    scene.update(dims[0] - 1, dims[1] - 1, 1.0,
                 label + "   step %d" % int(clogsim_style.field_number(image, "Step", -1)))
    return scene.view


def k_view(run_dir, size):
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
    view.ViewSize = size
    view.ShowLegend = 0  # one curve, named by the axis title
    scale = max(0.6, size[1] / 720.0)  # the type of 1280 x 720, as the other views
    for axis in ("Left", "Bottom"):
        setattr(view, axis + "AxisTitleFontSize", int(round(20 * scale)))
        setattr(view, axis + "AxisLabelFontSize", int(round(16 * scale)))
        setattr(view, axis + "AxisTitleBold", 0)
    return view


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--save", metavar="OUT_DIR", help="write the three views of the last time step here")
    ap.add_argument("--size", default="1280x720", help="image size of --save, WIDTHxHEIGHT (default 1280x720)")
    args = ap.parse_args()
    try:
        size = [int(v) for v in args.size.lower().split("x")]
        if len(size) != 2 or min(size) < 16:
            raise ValueError
    except ValueError:
        print("study_views.py: --size must be WIDTHxHEIGHT, e.g. 1280x720, got %r" % args.size, file=sys.stderr)
        return 2
    for name in ("fields.pvd", "colloids.pvd", "deposits.pvd", "timeseries.csv"):
        if not os.path.exists(os.path.join(args.run_dir, name)):
            print(f"study_views.py: {args.run_dir} has no {name} (a run with colloids and VTK output is needed)",
                  file=sys.stderr)
            return 2
    probe = read_series(args.run_dir, "fields")
    times = list(probe.TimestepValues) if probe.TimestepValues else [0.0]
    time = times[-1]
    flow = flow_view(args.run_dir, time, size)
    deposits = deposit_view(args.run_dir, time, size)
    k = k_view(args.run_dir, size)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = time
    if not args.save:
        for v in (flow, deposits, k):
            Render(v)
        return 0
    os.makedirs(args.save, exist_ok=True)
    for view, name, shape in ((flow, "flow_colloids.png", size), (deposits, "deposits.png", size),
                              (k, "k_over_k0.png", size)):
        png = os.path.join(args.save, name)
        SaveScreenshot(png, view, ImageResolution=shape)
        if not os.path.exists(png) or not os.path.getsize(png):
            return 1
    return 0


if __name__ == "__main__":
    rc = main()
    sys.stdout.flush()
    os._exit(rc)  # see flow_view.py: ParaView 5.11's GLX teardown under xvfb-run fails after the work is done
