"""The standard flow-field view of a clogsim run, for ParaView.

    pvpython pipelines/paraview/flow_view.py RUN_DIR            # interactive (needs X)
    paraview --script=pipelines/paraview/flow_view.py           # in the GUI: set RUN_DIR below or via env
    xvfb-run -a pvbatch pipelines/paraview/flow_view.py RUN_DIR --save OUT_DIR   # screenshots, no X

Opens RUN_DIR/fields.pvd, colours the cells by speed, draws the averaged
velocity as arrows (Glyph on the cell centres) and, with --save, writes one
PNG per time step into OUT_DIR (flow_<step>.png). For a run with colloids,
study_views.py builds the flow with the discs, the deposit map and k/k0.
"""
import argparse
import os
import sys

from paraview.simple import (CellCenters, ColorBy, GetActiveViewOrCreate, GetAnimationScene, Glyph,
                             GetColorTransferFunction, GetScalarBar, PVDReader, Render, ResetCamera, SaveScreenshot, Show,
                             UpdatePipeline)


def build(run_dir):
    fields = PVDReader(registrationName="fields", FileName=os.path.join(run_dir, "fields.pvd"))
    view = GetActiveViewOrCreate("RenderView")
    view.InteractionMode = "2D"
    view.OrientationAxesVisibility = 0
    shown = Show(fields, view)
    shown.SetRepresentationType("Surface")
    ColorBy(shown, ("CELLS", "speed"))
    shown.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(GetColorTransferFunction("speed"), view)
    bar.Title, bar.ComponentTitle = "speed", "(a0/t0)"
    bar.WindowLocation = "Any Location"
    bar.Position = [0.80, 0.05]
    GetColorTransferFunction("speed").ApplyPreset("Viridis (matplotlib)", True)
    centres = CellCenters(registrationName="cell centres", Input=fields)
    arrows = Glyph(registrationName="velocity", Input=centres, GlyphType="Arrow")
    arrows.OrientationArray = ["POINTS", "velocity"]
    arrows.ScaleArray = ["POINTS", "speed"]
    # Longest arrow ~ 4 cells, whatever the flow speed (a0 per a0/t0).
    fields.UpdatePipeline()
    top = fields.CellData["speed"].GetRange()[1]
    arrows.ScaleFactor = 4.0 / top if top > 0 else 1.0
    arrows.GlyphMode = "Every Nth Point"
    arrows.Stride = 37  # a sparse, irregular-looking lattice of arrows
    arrowsShown = Show(arrows, view)
    ColorBy(arrowsShown, None)
    arrowsShown.AmbientColor = arrowsShown.DiffuseColor = [1.0, 1.0, 1.0]
    ResetCamera(view)
    return fields, view


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--save", metavar="OUT_DIR", help="write one PNG per time step here")
    args = ap.parse_args()
    fields, view = build(args.run_dir)
    if not args.save:
        Render(view)
        return 0
    os.makedirs(args.save, exist_ok=True)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = fields.TimestepValues
    times = [times] if isinstance(times, float) else list(times or [])
    for t in times:
        scene.AnimationTime = t
        UpdatePipeline(time=t, proxy=fields)
        step = int(round(t / dt_of(args.run_dir)))
        png = os.path.join(args.save, f"flow_{step:012d}.png")
        SaveScreenshot(png, view, ImageResolution=[800, 1400])
        if not os.path.getsize(png):
            return 1
    return 0 if times else 1  # no frame is a failure: the series was empty


def dt_of(run_dir):
    import tomllib
    with open(os.path.join(run_dir, "config.toml"), "rb") as f:
        return tomllib.load(f)["solvent"]["dt"]


if __name__ == "__main__":
    rc = main()
    # Under xvfb-run, ParaView 5.11's teardown of the GLX context fails
    # (GLXBadContext) and turns a finished job into exit status 1; every
    # screenshot is already on disk, so leave without the teardown.
    sys.stdout.flush()
    os._exit(rc)
