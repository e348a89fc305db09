#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Reads DIR/results.xdmf with meshio's XDMF time-series reader and compares everything it returns with the
HDF5 datasets (h5py): the points and cells with /mesh, and, at every step, the time and every field, bit for bit.
Every dataset of every step must be reached: a 6-component field through its six component datasets.

    read_with_meshio.py DIR      exit 0 when all agree, 1 (with the differences) otherwise
"""
import sys

import h5py
import meshio
import numpy as np

VOIGT = ("xx", "yy", "zz", "yz", "xz", "xy")


def main(folder):
    problems = []
    h5 = h5py.File(f"{folder}/results.h5", "r")
    with meshio.xdmf.TimeSeriesReader(f"{folder}/results.xdmf") as reader:
        points, cells = reader.read_points_cells()
        if not np.array_equal(points, h5["/mesh/coordinates"][:]):
            problems.append("points differ from /mesh/coordinates")
        if len(cells) != 1 or not np.array_equal(cells[0].data, h5["/mesh/connectivity"][:]):
            problems.append("cells differ from /mesh/connectivity")
        steps = sorted(h5["/steps"].keys())
        if reader.num_steps != len(steps):
            problems.append(f"meshio reads {reader.num_steps} steps, results.h5 has {len(steps)}")
        for k in range(min(reader.num_steps, len(steps))):
            group = h5["/steps"][steps[k]]
            t, point_data, cell_data = reader.read_data(k)
            if t != group.attrs["time"]:
                problems.append(f"step {k}: time {t}, results.h5 {group.attrs['time']}")
            read = dict(point_data)
            read.update({name: blocks[0] for name, blocks in cell_data.items()})
            read.pop("block_id", None)
            for name, dataset in group.items():
                values = dataset[:]
                if values.ndim == 2 and values.shape[1] == 6:  # reached through its components
                    for c, suffix in enumerate(VOIGT):
                        got = read.pop(f"{name}_{suffix}", None)
                        if got is None or not np.array_equal(got, values[:, c]):
                            problems.append(f"step {k}: {name}_{suffix} missing or not column {c} of {name}")
                    continue
                got = read.pop(name, None)
                if got is None:
                    if not any(name == f"{s}_{v}" for s in group for v in VOIGT):
                        problems.append(f"step {k}: meshio does not read {name}")
                    continue
                if not np.array_equal(got, values):
                    problems.append(f"step {k}: {name} differs from results.h5")
            for name in read:
                problems.append(f"step {k}: meshio reads {name}, which results.h5 does not hold")
            print(f"step {k}: t = {t:.6g} s, {len(point_data)} node and {len(cell_data)} cell fields read by meshio")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
