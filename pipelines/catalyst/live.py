# script-version: 2
"""Catalyst Live: watch a running clogsim capillary in the ParaView GUI.

    paraview &                     # then Catalyst > Connect... (port 22222), OK
    clogsim run --config my.toml --catalyst pipelines/catalyst/live.py --set output.catalyst_interval=100

(or `paraview --live 22222`, which connects at start-up). At every Catalyst
step (every output.catalyst_interval steps; CLOGSIM_LIVE_EVERY=N keeps only
multiples of N) the run offers its channels to the GUI: "fields" (solvent
cell fields), "colloids" (the discs, point data) and "deposits" (the deposit
map) appear under the catalyst: server of the Pipeline Browser; click the
eye next to one to extract it and see it in the view, which then follows
the run. Catalyst > Pause Simulation holds the run at a step (the GUI can
still change its pipeline), Continue lets it go on. Without a GUI
listening the run just goes on.

CLOGSIM_LIVE_URL=host:port chooses where the GUI listens (default
localhost:22222, ParaView's default). Nothing is rendered in the run: no X
server is needed here.
"""
import os

from paraview import catalyst
from paraview.simple import TrivialProducer

fields = TrivialProducer(registrationName="fields")
try:
    colloids = TrivialProducer(registrationName="colloids")
    deposits = TrivialProducer(registrationName="deposits")
except LookupError:  # a run without colloids offers the fields alone
    pass

options = catalyst.Options()
options.EnableCatalystLive = 1
options.CatalystLiveURL = os.environ.get("CLOGSIM_LIVE_URL", "localhost:22222")
options.CatalystLiveTrigger = "TimeStep"
options.CatalystLiveTrigger.Frequency = int(os.environ.get("CLOGSIM_LIVE_EVERY", "1"))
