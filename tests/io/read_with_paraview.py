# SPDX-License-Identifier: MIT
"""Opens DIR/results.xdmf with ParaView's three XDMF readers (Xdmf3ReaderS, Xdmf3ReaderT, the legacy XDMFReader)
and compares every array each returns at every time with the HDF5 datasets (h5py), bit for bit: each reader must
return every field of results.h5 (a 6-component field as its six components), under its name, nothing dropped.

    pvpython read_with_paraview.py DIR      exit 0 when all agree, 1 (with the differences) otherwise
"""
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT
from vtk.numpy_interface import dataset_adapter as dsa

VOIGT = ("xx", "yy", "zz", "yz", "xz", "xy")


def expected_fields(group):
    """name → (values, on cells) for every field of one step, 6-component ones split into their columns."""
    n_cells = group.file["/mesh/connectivity"].shape[0]
    out = {}
    for name, dataset in group.items():
        values = dataset[:]
        on_cells = dataset.attrs.get("center", b"") in (b"cell", "cell") or values.shape[0] == n_cells
        if values.ndim == 2 and values.shape[1] == 6:
            continue  # its columns are datasets of their own
        out[name] = (values, on_cells)
    return out


def unwrap(data):
    while data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return dsa.WrapDataObject(data)


def main(folder):
    problems = []
    h5 = h5py.File(f"{folder}/results.h5", "r")
    steps = sorted(h5["/steps"].keys())
    readers = {
        "Xdmf3ReaderS": lambda f: Xdmf3ReaderS(FileName=[f]),
        "Xdmf3ReaderT": lambda f: Xdmf3ReaderT(FileName=[f]),
        "XDMFReader": lambda f: XDMFReader(FileNames=[f]),
    }
    for label, make in readers.items():
        reader = make(f"{folder}/results.xdmf")
        times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
        if len(times) != len(steps):
            problems.append(f"{label}: {len(times)} times, results.h5 has {len(steps)} steps")
        for k, step in enumerate(steps):
            group = h5["/steps"][step]
            t = group.attrs["time"]
            reader.UpdatePipeline(t)
            data = unwrap(servermanager.Fetch(reader))
            got = {name: (np.array(data.PointData[name]), False) for name in data.PointData.keys()}
            got.update({name: (np.array(data.CellData[name]), True) for name in data.CellData.keys()})
            got.pop("block_id", None)
            if not np.array_equal(np.array(data.Points), h5["/mesh/coordinates"][:]):
                problems.append(f"{label} step {k}: points differ from /mesh/coordinates")
            for name, (values, on_cells) in expected_fields(group).items():
                if name not in got:
                    problems.append(f"{label} step {k}: {name} not read")
                    continue
                g, g_cells = got.pop(name)
                if g_cells != on_cells or not np.array_equal(g.reshape(values.shape), values):
                    problems.append(f"{label} step {k}: {name} differs from results.h5")
            for name in got:
                problems.append(f"{label} step {k}: reads {name}, which results.h5 does not hold")
        print(f"{label}: {len(steps)} steps compared")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
