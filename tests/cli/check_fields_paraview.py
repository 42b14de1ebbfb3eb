"""Loads a bulk file's XDMF with ParaView (run with pvpython) as a time series.

usage: pvpython check_fields_paraview.py BULK.xdmf TIME [TIME ...]

ParaView's XDMF Reader (and the Xdmf3 reader) must see the snapshot times as
its time steps and the cell, vertex and corner arrays; at each time step the
blocks "front", "corners" and "front_cracks" must hold that step's fields
and cracks, with the values of the HDF5 file (compared with h5py when
ParaView's Python has it, else only the sizes).
"""
import sys

from paraview import servermanager as sm
from paraview.simple import XDMFReader, Xdmf3ReaderS
from vtkmodules.util.numpy_support import vtk_to_numpy

path = sys.argv[1]
times = [float(x) for x in sys.argv[2:]]


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


fields = ["velocity", "strain", "stress", "strain_energy_density", "kinetic_energy_density"]
reader = XDMFReader(FileNames=[path])
if list(reader.TimestepValues) != times:
    fail(f"XDMF Reader time steps {list(reader.TimestepValues)}, expected {times}")
point_arrays = set(reader.PointArrayStatus)
cell_arrays = set(reader.CellArrayStatus)
for name in fields:
    if "vertex_" + name not in point_arrays or "corner_" + name not in point_arrays:
        fail(f"point arrays {sorted(point_arrays)} lack vertex_/corner_{name}")
    if "cell_" + name not in cell_arrays:
        fail(f"cell arrays {sorted(cell_arrays)} lack cell_{name}")

try:
    import h5py
except ImportError:
    h5py = None
h5 = h5py.File(path[:-5] + ".h5", "r") if h5py else None

for k, t in enumerate(times):
    reader.UpdatePipeline(t)
    data = sm.Fetch(reader)
    blocks = {data.GetMetaData(i).Get(data.NAME()): data.GetBlock(i) for i in range(data.GetNumberOfBlocks())}
    for name in ("mesh", "front", "corners"):
        if name not in blocks:
            fail(f"t={t}: blocks {sorted(blocks)}, no {name}")
    front, corners = blocks["front"], blocks["corners"]
    if corners.GetNumberOfPoints() != 3 * front.GetNumberOfCells():
        fail(f"t={t}: corner mesh has {corners.GetNumberOfPoints()} points for {front.GetNumberOfCells()} triangles")
    sed = vtk_to_numpy(front.GetCellData().GetArray("cell_strain_energy_density"))
    ked = vtk_to_numpy(corners.GetPointData().GetArray("corner_kinetic_energy_density"))
    stress = vtk_to_numpy(front.GetPointData().GetArray("vertex_stress"))
    if stress.shape != (front.GetNumberOfPoints(), 3):
        fail(f"t={t}: vertex_stress has shape {stress.shape}")
    if h5 is not None:
        g = h5[f"/fields/{k}"]
        for got, want, what in ((sed, g["cell/strain_energy_density"][:], "cell_strain_energy_density"),
                                (ked, g["corner/kinetic_energy_density"][:], "corner_kinetic_energy_density"),
                                (stress, g["vertex/stress"][:], "vertex_stress")):
            if got.shape != want.shape or (got != want).any():
                fail(f"t={t}: ParaView's {what} differs from the HDF5 file")
        if len(g["cracks/edges"]) and blocks.get("front_cracks") is None:
            fail(f"t={t}: no front_cracks block")
        if "front_cracks" in blocks and blocks["front_cracks"].GetNumberOfCells() != len(g["cracks/edges"]):
            fail(f"t={t}: {blocks['front_cracks'].GetNumberOfCells()} crack cells, {len(g['cracks/edges'])} in the HDF5 file")

reader3 = Xdmf3ReaderS(FileName=path)
if list(reader3.TimestepValues) != times:
    fail(f"Xdmf3 reader time steps {list(reader3.TimestepValues)}, expected {times}")
print(f"ok   ParaView {'(values compared with h5py) ' if h5 else ''}reads {len(times)} time steps with the cell, vertex and corner arrays")
