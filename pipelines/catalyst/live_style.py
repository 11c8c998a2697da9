"""Draws Catalyst Live extracts in the ParaView GUI the way clogsim does.

In the GUI connected to a run of live.py, after clicking the eye next to
"fields" and "colloids" under catalyst: in the Pipeline Browser: View >
Python Shell > Run Script, choose this file. The active view then shows the
capillary horizontally, the speed in viridis from 0 to the 99th percentile of
the cell speeds, and the discs at their true radius coloured by state (free
white, on the wall orange, in a deposit magenta), with the legends beside
the data, as `clogsim render --view flow` (pipelines/paraview/clogsim_style.py).
Run it again to follow the colour range of later steps.
"""
import importlib
import os
import sys

from paraview.simple import (ColorBy, FindSource, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetDisplayProperties, GetScalarBar, Render, servermanager)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "paraview"))
import clogsim_style  # noqa: E402  (pipelines/paraview/clogsim_style.py)

clogsim_style = importlib.reload(clogsim_style)  # the GUI's Python keeps modules between runs

view = GetActiveViewOrCreate("RenderView")
width, height = view.GetRenderWindow().GetSize()  # the widget's pixels (ViewSize is not, in the GUI)
scale = max(0.6, height / 720.0)
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = clogsim_style.BACKGROUND
fields = FindSource("Extract: fields")
if fields is not None:
    shown = GetDisplayProperties(fields, view)
    ColorBy(shown, ("CELLS", "speed"))
    data = servermanager.Fetch(fields)
    lut = GetColorTransferFunction("speed")
    top = clogsim_style.speed_top(clogsim_style.cell_values(data, "speed"))
    clogsim_style.speed_colours(lut, top)
    bar = GetScalarBar(lut, view)
    clogsim_style.style_speed_bar(bar, scale)
    bar.CustomLabels = [top * k / 4.0 for k in range(5)]
    shown.SetScalarBarVisibility(view, True)
    lx, ly = [d - 1 for d in data.GetDimensions()[:2]]
    clogsim_style.frame_camera(view, lx, ly, width, height, max(1.5, 0.04 * lx))
discs = FindSource("Extract: colloids")
if discs is not None:
    shown = GetDisplayProperties(discs, view)
    shown.SetRepresentationType("Point Gaussian")
    shown.ShaderPreset = "Plain circle"
    shown.ScaleByArray = 0
    radius = servermanager.Fetch(discs).GetPointData().GetArray("radius")
    shown.GaussianRadius = radius.GetValue(0) if radius is not None and radius.GetNumberOfTuples() else 1.5
    shown.Position = [0.0, 0.0, -0.5]  # in front of the field, seen from -z
    ColorBy(shown, ("POINTS", "state"))
    clogsim_style.state_colours(GetColorTransferFunction("state"))
    shown.SetScalarBarVisibility(view, True)
    clogsim_style.style_state_legend(GetScalarBar(GetColorTransferFunction("state"), view), scale)
    GetScalarBar(GetColorTransferFunction("radius"), view).Visibility = 0
Render(view)
