# script-version: 2
"""The flow view of a clogsim run rendered in situ to PNG (ParaView Catalyst).

    xvfb-run -a -s "-screen 0 1920x1080x24 +extension GLX" \\
        clogsim run --config my.toml --catalyst pipelines/catalyst/view.py --set output.catalyst_interval=1000

At every Catalyst step (every output.catalyst_interval steps; set
CLOGSIM_VIEW_EVERY=N to keep only steps that are multiples of N) ParaView
draws the solvent speed of the "fields" channel with the discs of the
"colloids" channel coloured by state, by the rules of `clogsim render --view
flow` (pipelines/paraview/clogsim_style.py: the capillary horizontal, speed
from 0 to the 99th percentile of the cell speeds, legends beside the data),
and writes RUN/catalyst/view/frame_<step>.png, CLOGSIM_VIEW_SIZE pixels
(default 1280x720). `clogsim movie RUN/catalyst/view` encodes them.

ParaView's Debian build renders through X only: run clogsim under xvfb-run
as above (without an X server the script stops the run at its first view,
saying so). Frames of output.frame_interval are drawn by clogsim itself with
no X server at all (OSMesa) and stay the way to make movies of long runs;
this script is for ParaView pipelines of one's own, drawn while the run goes.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "paraview"))
import clogsim_style  # noqa: E402  (pipelines/paraview/clogsim_style.py)
from paraview import catalyst  # noqa: E402
from paraview.simple import CreateExtractor, TrivialProducer  # noqa: E402

EVERY = int(os.environ.get("CLOGSIM_VIEW_EVERY", "1"))
WIDTH, HEIGHT = [int(v) for v in os.environ.get("CLOGSIM_VIEW_SIZE", "1280x720").lower().split("x")]

fields = TrivialProducer(registrationName="fields")
try:
    colloids = TrivialProducer(registrationName="colloids")
except LookupError:  # a run without colloids: the flow alone
    colloids = None
scene = clogsim_style.FlowScene(fields, colloids, WIDTH, HEIGHT)

frames = CreateExtractor("PNG", scene.view, registrationName="flow_view")
frames.Trigger = "TimeStep"
frames.Trigger.Frequency = EVERY
frames.Writer.FileName = "frame_{timestep:012d}.png"
frames.Writer.ImageResolution = [WIDTH, HEIGHT]

options = catalyst.Options()
options.ExtractsOutputDirectory = "catalyst/view"
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY


def catalyst_execute(info):
    # This step's box, colour range and time, before the extractor renders.
    image = fields.GetClientSideObject().GetOutputDataObject(0)
    dims = image.GetDimensions()
    physical = clogsim_style.field_number(image, "PhysicalTime")
    per_t0 = physical / info.time if info.time > 0 and physical == physical else 0.0
    label = clogsim_style.time_label(info.time, per_t0) + "   step %d" % info.timestep
    top = clogsim_style.speed_top(clogsim_style.cell_values(image, "speed"))
    scene.update(dims[0] - 1, dims[1] - 1, top, label)
