# script-version: 2.0
# Catalyst state generated using paraview version 5.11.0

#### import the simple module from the paraview
from paraview.simple import *
#### disable automatic camera reset on 'Show'
paraview.simple._DisableFirstRenderCameraReset()

# ----------------------------------------------------------------
# setup the data processing pipelines
# ----------------------------------------------------------------

# create a new 'PVD Reader'
fieldspvd = PVDReader(registrationName='fields.pvd', FileName='out/run/fields.pvd')
fieldspvd.CellArrays = ['velocity', 'speed', 'density', 'temperature', 'vorticity']

# create a new 'Calculator'
vy_abs = Calculator(registrationName='vy_abs', Input=fieldspvd)
vy_abs.AttributeType = 'Cell Data'
vy_abs.ResultArrayName = 'vy_abs'
vy_abs.Function = 'abs(velocity_Y)'

# ----------------------------------------------------------------
# setup extractors
# ----------------------------------------------------------------

# create extractor
vTI1 = CreateExtractor('VTI', vy_abs, registrationName='VTI1')
# trace defaults for the extractor.
vTI1.Trigger = 'TimeStep'

# init the 'VTI' selected for 'Writer'
vTI1.Writer.FileName = 'vy_abs_{timestep:06d}.pvti'

# ----------------------------------------------------------------
# restore active source
SetActiveSource(vTI1)
# ----------------------------------------------------------------

# ------------------------------------------------------------------------------
# Catalyst options
from paraview import catalyst
options = catalyst.Options()
options.ExtractsOutputDirectory = 'catalyst/saved_state'
options.GlobalTrigger = 'TimeStep'
options.CatalystLiveTrigger = 'TimeStep'

# ------------------------------------------------------------------------------
if __name__ == '__main__':
    from paraview.simple import SaveExtractsUsingCatalystOptions
    # Code for non in-situ environments; if executing in post-processing
    # i.e. non-Catalyst mode, let's generate extracts using Catalyst options
    SaveExtractsUsingCatalystOptions(options)
