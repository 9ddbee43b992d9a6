# pvbatch script: renders the last frame of a transom run's .pvd as a PNG, with a fixed camera on
# the stern in the body frame (x = -Xi, so the transom is at x = 0 and the wake at x < 0).
# Usage: pvbatch render_transom.py SERIES.pvd OUT.png DRAFT_m LAMBDA0_m DX_m
import sys

import math

from paraview.simple import (Calculator, ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,
                             PVDReader, SaveScreenshot, Show, Threshold, UpdatePipeline)

pvd, png = sys.argv[1], sys.argv[2]
T, lambda0, dx = (float(v) for v in sys.argv[3:6])

reader = PVDReader(FileName=pvd)
times = list(reader.TimestepValues)
last = times[-1] if times else 0.0
UpdatePipeline(time=last, proxy=reader)
info = reader.GetDataInformation()
points = info.GetNumberOfPoints()
for name in ("Velocity", "Pressure", "Type", "Xi"):
    if reader.PointData.GetArray(name) is None:
        sys.exit("render_transom: array %s missing in %s" % (name, pvd))
if points == 0:
    sys.exit("render_transom: no points in the last frame of %s" % pvd)

bodyFrame = Calculator(Input=reader, ResultArrayName="bodyframe", Function="-Xi*iHat + coordsY*jHat")
bodyFrame.CoordinateResults = 1
fluid = Threshold(Input=bodyFrame, Scalars=["POINTS", "Type"])
walls = Threshold(Input=bodyFrame, Scalars=["POINTS", "Type"])
try:  # ParaView 5.10+
    fluid.LowerThreshold, fluid.UpperThreshold = 0, 0
    walls.LowerThreshold, walls.UpperThreshold = 1, 2
except AttributeError:
    fluid.ThresholdRange = [0, 0]
    walls.ThresholdRange = [1, 2]

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1600, 700]
view.ViewTime = last
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

fluidShow = Show(fluid, view)
fluidShow.SetRepresentationType("Point Gaussian")
fluidShow.GaussianRadius = 0.5 * dx
# The open channel's velocities are the body frame's; its TankSpeed is the tank frame's, as the towed
# tank's Velocity.
if reader.PointData.GetArray("TankSpeed") is not None:
    ColorBy(fluidShow, ("POINTS", "TankSpeed"))
    lut = GetColorTransferFunction("TankSpeed")
else:
    ColorBy(fluidShow, ("POINTS", "Velocity", "Magnitude"))
    lut = GetColorTransferFunction("Velocity")
lut.ApplyPreset("Cool to Warm", True)
U = math.sqrt(9.81 * lambda0 / (2.0 * math.pi))  # lambda0 = 2 pi U^2 / g
lut.RescaleTransferFunction(0.0, 1.5 * U)  # a fixed range: frames and runs compare by eye
fluidShow.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title, bar.ComponentTitle = "speed (tank frame)", "[m/s]"
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]  # the default white vanishes on the white background
bar.Orientation = "Horizontal"
bar.WindowLocation = "Any Location"
bar.Position = [0.03, 0.82]
bar.ScalarBarLength = 0.3
bar.AddRangeLabels = 0
wallShow = Show(walls, view)
wallShow.SetRepresentationType("Point Gaussian")
wallShow.GaussianRadius = 0.5 * dx
wallShow.ColorArrayName = ["POINTS", ""]
wallShow.AmbientColor = wallShow.DiffuseColor = [0.35, 0.35, 0.35]

# Fixed camera: from 12 T ahead of the transom (the body) to 1.2 lambda0 behind it.
left, right = -1.2 * lambda0, 12.0 * T
view.CameraParallelProjection = 1
view.CameraFocalPoint = [0.5 * (left + right), -1.0 * T, 0.0]
view.CameraPosition = [0.5 * (left + right), -1.0 * T, 10.0 * lambda0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelScale = 0.5 * (right - left) * view.ViewSize[1] / view.ViewSize[0]
SaveScreenshot(png, view, ImageResolution=view.ViewSize)
print("render_transom: %d points at t = %g s -> %s" % (points, last, png))
