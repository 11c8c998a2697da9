# script-version: 2
"""Reduced extracts of a clogsim run, in situ (ParaView Catalyst).

    clogsim run --config my.toml --catalyst pipelines/catalyst/extracts.py --set output.catalyst_interval=1000

At every Catalyst step (every output.catalyst_interval steps; set
CLOGSIM_EXTRACTS_EVERY=N in the environment to keep only steps that are
multiples of N) this writes into RUN/catalyst/extracts/:

  deposit_contour_<step>.pvtp the outline of the deposits: the iso-line
                              occupancy = 0.5 of the deposit map (channel
                              "deposits", cell data taken to the points first),
                              with the point array occupancy
  speed_slice_<step>.pvti     the solvent across the capillary half-way along
                              it: the row floor(Ly/2) of cells of the "fields"
                              channel (image data, Lx x 1 cells), with every
                              field array (speed, velocity, density, ...)
  colloids_<step>.pvtu        the discs (channel "colloids") with all their
                              arrays, as the colloids/ series

VTK XML files, which ParaView opens (File > Open; a group of steps opens as a
time series): ParaView's MPI build writes the parallel kind, each .pvtp /
.pvti / .pvtu naming its pieces (one per rank) in the folder of the same
name. The row is cut out of the image as it is (ExtractSubset), which costs
half of what a plane Slice through the image costs in situ. The
contour and the colloids need a run with colloids; without colloids only
the slice is written. Steps are zero-padded to twelve digits, as in the series of the run folder.
"""
import os

from paraview import catalyst
from paraview.simple import CellDatatoPointData, Contour, CreateExtractor, ExtractSubset, TrivialProducer

EVERY = int(os.environ.get("CLOGSIM_EXTRACTS_EVERY", "1"))

fields = TrivialProducer(registrationName="fields")
row = ExtractSubset(registrationName="speed_slice", Input=fields)

extractors = [("speed_slice", "VTI", row)]
try:
    colloids = TrivialProducer(registrationName="colloids")
    deposits = TrivialProducer(registrationName="deposits")
except LookupError:  # a run without colloids has neither channel
    colloids = deposits = None
if deposits is not None:
    at_points = CellDatatoPointData(registrationName="deposit_points", Input=deposits)
    outline = Contour(registrationName="deposit_contour", Input=at_points)
    outline.ContourBy = ["POINTS", "occupancy"]
    outline.Isosurfaces = [0.5]
    outline.ComputeScalars = 1
    extractors += [("deposit_contour", "VTP", outline), ("colloids", "VTU", colloids)]

for name, kind, source in extractors:
    extractor = CreateExtractor(kind, source, registrationName=name)
    extractor.Trigger = "TimeStep"
    extractor.Trigger.Frequency = EVERY
    # ParaView's MPI build writes parallel files (.pvtp, .pvtu: one piece per rank in a folder of the same name).
    extension = os.path.splitext(extractor.Writer.FileName)[1]
    extractor.Writer.FileName = name + "_{timestep:012d}" + extension

options = catalyst.Options()
options.ExtractsOutputDirectory = "catalyst/extracts"
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY

placed = False


def catalyst_execute(info):
    # The box is known from the first data: the row of cells half-way along (point indices j..j+1).
    global placed
    if not placed:
        i0, i1, j0, j1, _, _ = fields.GetDataInformation().GetExtent()
        j = (j1 - j0) // 2
        row.VOI = [i0, i1, j, j + 1, 0, 0]
        placed = True
