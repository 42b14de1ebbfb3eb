"""The paper's Figs. 4-6 view of one field snapshot, rendered by ParaView.

Usage: pvbatch warp_snapshot.py BULK.xdmf OUT.png TIME [HEIGHT]

(pvbatch needs an X display; on a headless machine: xvfb-run -a pvbatch ...)
The script version of the recipe of docs/store.md: the block "front" of the
XDMF Reader, Warp By Scalar with the star-averaged vertex kinetic energy
density (scaled so that its largest value at TIME is HEIGHT metres, default
0.3), coloured by the cell strain energy density [J/m^3].
"""
import sys

from paraview import servermanager as sm
from paraview.simple import (ColorBy, ExtractBlock, GetActiveViewOrCreate, GetColorTransferFunction, Render,
                             SaveScreenshot, Show, WarpByScalar, XDMFReader)

xdmf, out, time = sys.argv[1], sys.argv[2], float(sys.argv[3])
height = float(sys.argv[4]) if len(sys.argv) > 4 else 0.3
reader = XDMFReader(FileNames=[xdmf])
step = min(reader.TimestepValues, key=lambda t: abs(t - time))
front = ExtractBlock(Input=reader, Selectors=["/Root/front"])
front.UpdatePipeline(step)
data = sm.Fetch(front)
block = data.GetBlock(0)
kinetic_max = block.GetPointData().GetArray("vertex_kinetic_energy_density").GetRange()[1]
warp = WarpByScalar(Input=front, Scalars=["POINTS", "vertex_kinetic_energy_density"],
                    ScaleFactor=height / kinetic_max if kinetic_max > 0 else 0.0)
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 700]
view.ViewTime = step
view.OrientationAxesVisibility = 0
shown = Show(warp, view)
ColorBy(shown, ("CELLS", "cell_strain_energy_density"))
lut = GetColorTransferFunction("cell_strain_energy_density")
lut.ApplyPreset("Turbo", True)
shown.RescaleTransferFunctionToDataRange(False, True)
shown.SetScalarBarVisibility(view, True)
Render(view)  # the first render resets the camera: place it after
view.CameraPosition = [0.0, -2.3, 1.6]
view.CameraFocalPoint = [0.0, 0.0, 0.05]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(out, view)
print(f"wrote {out}: t = {step:g} s, largest kinetic energy density {kinetic_max:g} J/m^3 drawn {height} m high")
