"""The rules of clogsim's flow view (render/FlowView.cpp, `clogsim render --view flow`) for ParaView.

Shared by pipelines/paraview/study_views.py (a run folder, after the run) and
pipelines/catalyst/view.py (in situ), so the three draw one picture:
  * the capillary horizontal, flow from left to right: screen x is the
    simulation's y (along), screen y its x (across, the x = 0 wall at the
    bottom), one a0 the same on both axes; grey walls above and below;
  * the solvent speed in viridis from 0 to the 99th percentile of the cell
    speeds (a few near-empty cells at the walls are much faster and would
    leave the rest of the map dark);
  * discs at their true radius, white free, orange on the wall, magenta in
    a deposit, with a dark outline;
  * the legends beside the data: the speed bar ("speed (a0/t0)") at the
    right, the disc states in a row under the capillary; the time
    ("t = 2.6 h" once calibrated, else in t0), k/k0 when known and the step
    at the top left; "flow -->" under the lower wall.
Sizes follow the image height as in FlowView (fonts of 1280 x 720 scaled).
"""
import math

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar, Glyph, Plane, Show,
                             Text)

BACKGROUND = [0.08, 0.09, 0.12]
WALL_COLOUR = [0.55, 0.55, 0.58]
OUTLINE_COLOUR = [0.05, 0.05, 0.08]
# state: (label, colour) as render/FlowView.cpp's discColour()
DISC_STATES = [("free", [0.97, 0.97, 0.97]), ("on the wall", [1.0, 0.50, 0.05]),
               ("in a deposit", [0.93, 0.16, 0.62])]
# matplotlib's viridis sampled every 0.1, as render/FlowView.cpp
VIRIDIS = [(0.0, 0.267, 0.005, 0.329), (0.1, 0.283, 0.141, 0.458), (0.2, 0.254, 0.265, 0.530),
           (0.3, 0.207, 0.372, 0.553), (0.4, 0.164, 0.471, 0.558), (0.5, 0.128, 0.567, 0.551),
           (0.6, 0.135, 0.659, 0.518), (0.7, 0.208, 0.719, 0.473), (0.8, 0.478, 0.821, 0.318),
           (0.9, 0.741, 0.873, 0.150), (1.0, 0.993, 0.906, 0.144)]


def speed_top(values):
    """The 99th percentile of the cell speeds (the value at rank 0.99 (n - 1), as clogsim render)."""
    v = sorted(values)
    if not v:
        return 1.0
    top = v[int(0.99 * (len(v) - 1))]
    return top if top > 0.0 else 1.0


def time_label(time, seconds_per_time):
    """"t = 2.6 h" with a calibrated time (seconds per t0 > 0), else "t = 2500 t0"."""
    if seconds_per_time and seconds_per_time > 0.0 and not math.isnan(seconds_per_time):
        return "t = %.3g h" % (time * seconds_per_time / 3600.0)
    return "t = %.4g t0" % time


def cell_values(image, name):
    """The values of a cell array of a vtkImageData as a list."""
    a = image.GetCellData().GetArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())] if a else []


def field_number(data, name, default=float("nan")):
    a = data.GetFieldData().GetArray(name) if data else None
    return a.GetValue(0) if a is not None and a.GetNumberOfTuples() else default


def _flat(display, colour=None):
    """Colours as given: no shading of the flat 2-D scene."""
    display.Ambient = 1.0
    display.Diffuse = 0.0
    display.Specular = 0.0
    if colour is not None:
        display.AmbientColor = colour
        display.DiffuseColor = colour


def _text(view, scale, size, colour, bold=False):
    source = Text()
    shown = Show(source, view)
    shown.WindowLocation = "Any Location"
    shown.FontFamily = "Arial"
    shown.FontSize = int(round(size * scale))
    shown.Color = colour
    shown.Bold = 1 if bold else 0
    shown.Shadow = 0
    shown.TextScaleMode = "None"
    shown.Justification = "Left"
    return source, shown


def frame_camera(view, lx, ly, width, height, wall=0.0, across=0.0):
    """Points the camera of `view` (width x height pixels) at the lx x ly capillary as FlowView::frameCamera.

    Horizontal, flow to the right: the camera looks from -z with the
    simulation's x up. The capillary and its walls (`wall` a0 thick) fill 82 %
    of the width (the strip at the right holds the speed bar) and at most 70 %
    of the height (the top holds the annotation). Returns the normalised
    viewport position of the inlet (y = 0) at `across` (a0, the simulation's x).
    """
    aspect = width / float(height)
    visible = max(ly / 0.82, (lx + 2 * wall) / 0.70 * aspect)
    centre_along = -0.03 * visible + 0.5 * visible
    centre_across = 0.5 * lx + 0.04 * visible / aspect
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [centre_across, centre_along, 0.0]
    view.CameraPosition = [centre_across, centre_along, -100.0]
    view.CameraViewUp = [1.0, 0.0, 0.0]
    view.CameraParallelScale = 0.5 * visible / aspect
    visible_height = visible / aspect
    return ((0.0 - (centre_along - 0.5 * visible)) / visible,
            (across - (centre_across - 0.5 * visible_height)) / visible_height)


def style_speed_bar(bar, scale, title="speed", unit="(a0/t0)"):
    """The speed bar of FlowView: at the right, two-line title, five labels %.3g (CustomLabels set by the caller)."""
    bar.Title = title + ("\n" + unit if unit else "")  # two lines above the bar, as FlowView
    bar.ComponentTitle = ""
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [0.885, 0.10]
    bar.ScalarBarLength = 0.72
    bar.ScalarBarThickness = int(round(48 * scale))
    bar.TitleFontFamily = bar.LabelFontFamily = "Arial"
    bar.TitleFontSize = bar.LabelFontSize = int(round(20 * scale))
    bar.TitleColor = bar.LabelColor = [0.95, 0.95, 0.95]
    bar.TitleBold = bar.LabelBold = 0
    bar.TitleShadow = bar.LabelShadow = 0
    bar.HorizontalTitle = 1
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = "%.3g"
    bar.RangeLabelFormat = "%.3g"
    bar.AddRangeLabels = 0
    bar.UseCustomLabels = 1  # five labels, 0 to the top, as FlowView
    bar.DrawTickMarks = 0
    bar.DrawScalarBarOutline = 0


def style_state_legend(legend, scale):
    """The disc legend of FlowView: a row of colours under the capillary."""
    legend.Title = ""
    legend.ComponentTitle = ""
    legend.WindowLocation = "Any Location"
    legend.Orientation = "Horizontal"
    legend.Position = [0.30, 0.075]
    legend.ScalarBarLength = 0.40
    legend.ScalarBarThickness = int(round(16 * scale))
    legend.LabelFontFamily = "Arial"
    legend.LabelFontSize = int(round(20 * scale))
    legend.LabelColor = [0.9, 0.9, 0.9]
    legend.LabelBold = 0
    legend.LabelShadow = 0
    legend.DrawScalarBarOutline = 0
    legend.TextPosition = "Ticks right/top, annotations left/bottom"


def state_colours(lut):
    """Disc states as categories: free white, on the wall orange, in a deposit magenta."""
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = sum([[str(k), label] for k, (label, _) in enumerate(DISC_STATES)], [])
    lut.IndexedColors = sum([colour for _, colour in DISC_STATES], [])


def speed_colours(lut, top):
    """viridis from 0 to `top`."""
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.RGBPoints = sum([[at * top, r, g, b] for at, r, g, b in VIRIDIS], [])
    lut.RescaleTransferFunction(0.0, top)


class FlowScene:
    """The flow view of `fields` (cell array speed) with the discs of `colloids` (or None) in a new render view.

    Call update() with the box and this step's numbers before each render.
    Another cell array of the same grid is drawn the same way with `array`,
    its bar `title` and `unit`, and a ParaView colour `preset` (None: viridis).
    """

    def __init__(self, fields, colloids, width=1280, height=720, array="speed", title="speed", unit="(a0/t0)",
                 preset=None):
        self.width, self.height = width, height
        self.scale = max(0.6, height / 720.0)
        view = CreateView("RenderView")
        view.ViewSize = [width, height]
        view.OrientationAxesVisibility = 0
        view.UseColorPaletteForBackground = 0
        view.Background = BACKGROUND
        view.CameraParallelProjection = 1
        view.InteractionMode = "2D"
        self.view = view

        self.field = Show(fields, view)
        self.field.SetRepresentationType("Surface")
        ColorBy(self.field, ("CELLS", array))
        _flat(self.field)
        self.preset = preset
        self.lut = GetColorTransferFunction(array)
        if preset:
            self.lut.ApplyPreset(preset, True)
        self.lut.AutomaticRescaleRangeMode = "Never"
        self.lut.ColorSpace = "RGB"
        self.lut.NumberOfTableValues = 256
        self.lut.Discretize = 1
        self.field.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(self.lut, view)
        style_speed_bar(bar, self.scale, title, unit)
        self.bar = bar

        self.walls = [Plane(), Plane()]
        for wall in self.walls:
            _flat(Show(wall, view), WALL_COLOUR)

        self.discs = None
        if colloids is not None:
            self.discs = self._discs(colloids)
            shown = Show(self.discs, view)
            ColorBy(shown, ("POINTS", "state"))
            _flat(shown)
            shown.Position = [0.0, 0.0, -0.5]  # the camera looks from -z: in front of the field
            state_colours(GetColorTransferFunction("state"))
            shown.SetScalarBarVisibility(view, True)
            style_state_legend(GetScalarBar(GetColorTransferFunction("state"), view), self.scale)
            self.outline = self._discs(colloids)  # a second source: Show() of the same one returns its display
            ring = Show(self.outline, view)
            ring.SetRepresentationType("Wireframe")
            ring.ColorArrayName = ["POINTS", ""]  # solid colour
            _flat(ring, OUTLINE_COLOUR)
            ring.LineWidth = max(1.0, self.scale)
            ring.Position = [0.0, 0.0, -0.6]

        self.annotation, shown = _text(view, self.scale, 28, [1.0, 1.0, 1.0])
        shown.Position = [0.02, 0.91]
        self.flow_label, self.flow_label_shown = _text(view, self.scale, 22, [0.8, 0.8, 0.8])
        self.flow_label.Text = "flow  -->"

    @staticmethod
    def _discs(colloids):
        # A flat 40-sided cylinder turned to face the camera: a disc (the 2-D
        # circle glyph of ParaView 5.11 is an octagon), whose wireframe is its outline.
        circles = Glyph(Input=colloids, GlyphType="Cylinder")
        circles.GlyphType.Resolution = 40
        circles.GlyphType.Radius = 0.5
        circles.GlyphType.Height = 0.01
        circles.GlyphTransform.Rotate = [90.0, 0.0, 0.0]
        circles.ScaleArray = ["POINTS", "radius"]
        circles.ScaleFactor = 2.0  # the cylinder has diameter 1
        circles.OrientationArray = ["POINTS", "No orientation array"]
        circles.GlyphMode = "All Points"
        return circles

    def update(self, lx, ly, top, annotation):
        """Frames the lx x ly capillary (a0), colours the array from 0 to `top` and writes `annotation`."""
        t = max(1.5, 0.04 * lx)  # wall thickness drawn, as clogsim render
        self.walls[0].Origin, self.walls[0].Point1, self.walls[0].Point2 = [-t, 0, 0], [0, 0, 0], [-t, ly, 0]
        self.walls[1].Origin, self.walls[1].Point1, self.walls[1].Point2 = [lx, 0, 0], [lx + t, 0, 0], [lx, ly, 0]
        u, v_top = frame_camera(self.view, lx, ly, self.width, self.height, t, -1.5 * t)
        self.flow_label_shown.Position = [u, v_top - 1.25 * 22 * self.scale / self.height]
        if self.preset:
            self.lut.RescaleTransferFunction(0.0, top)
        else:
            speed_colours(self.lut, top)
        self.bar.CustomLabels = [top * k / 4.0 for k in range(5)]
        self.annotation.Text = annotation
