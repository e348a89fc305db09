#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Reading a funnel run's results.h5 along the lines the paper plots (§6, Figures 12-21): through the thickness on
the centreline, and along the perimeter (wide face from the centreline to the corner, then the narrow face down to
the y = 0 mirror plane). Shared by plot_funnel.py and the studies; no pictures here.

Tangential stress: the in-plane stress rotated to the local mold tangent t = (−n_y, n_x), n the mold normal of the
nearest contact node (the `mold_normal` output), σ_t = t·σ·t. Depths are measured in the reference configuration
along the mold normal from the outer surface. Stresses at a depth are cell-centre values interpolated linearly
along the normal (a cell average at the surface would move with the cell size)."""
import os

import h5py
import numpy as np

SOLIDUS, LIQUIDUS = 1411.79, 1500.7  # °C, the paper's 0.27 %C steel as the solver resolves it


class Run:
    """One run: mesh, steps (time-sorted), and the outer surface found from the mold normals."""

    def __init__(self, run_dir):
        self.dir = run_dir
        self.h5 = h5py.File(os.path.join(run_dir, "results.h5"), "r")
        self.X = self.h5["/mesh/coordinates"][:]
        self.conn = self.h5["/mesh/connectivity"][:]
        self.dim = int(self.h5["/mesh"].attrs["dimension"])
        self.steps = sorted(((float(g.attrs["time"]), g) for g in (self.h5["/steps"][n] for n in self.h5["/steps"])),
                            key=lambda p: p[0])
        self.centres = self.X[self.conn].mean(axis=1)

    def step(self, t):
        """The output step nearest to t."""
        return min(self.steps, key=lambda p: abs(p[0] - t))

    def plane_nodes(self, z):
        """Nodes of the section nearest to z (all nodes in 2D)."""
        if self.dim == 2:
            return np.arange(len(self.X))
        zs = np.unique(np.round(self.X[:, 2], 9))
        z0 = zs[np.argmin(np.abs(zs - z))]
        return np.where(np.abs(self.X[:, 2] - z0) < 1e-9)[0]

    def surface(self, step, z=None):
        """Outer surface nodes of one section ordered along the perimeter: (nodes, arc length s, normals (n x 2))."""
        n = step["mold_normal"][:]
        nodes = self.plane_nodes(z if z is not None else 0.0)
        nodes = nodes[np.hypot(n[nodes, 0], n[nodes, 1]) > 0.5]
        x, y = self.X[nodes, 0], self.X[nodes, 1]
        wide = n[nodes, 1] < -0.7  # the wide face's normal points down (−y), the narrow face's to −x
        order = np.concatenate([nodes[wide][np.argsort(x[wide])], nodes[~wide][np.argsort(-y[~wide])]])
        xy = self.X[order, :2]
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
        return order, s, n[order, :2]

    def cells_of_section(self, z=None):
        """Cells of the layer nearest to z (all in 2D), and the weights to interpolate the layers around z."""
        if self.dim == 2:
            return [(np.arange(len(self.conn)), 1.0)]
        zc = np.unique(np.round(self.centres[:, 2], 9))
        k = int(np.searchsorted(zc, z))
        k = min(max(k, 1), len(zc) - 1)
        w = (z - zc[k - 1]) / (zc[k] - zc[k - 1])
        w = min(max(w, 0.0), 1.0)
        return [(np.where(np.abs(self.centres[:, 2] - zc[k - 1]) < 1e-9)[0], 1.0 - w),
                (np.where(np.abs(self.centres[:, 2] - zc[k]) < 1e-9)[0], w)]

    def normal_profile(self, step, values, p, normal, depths, z=None, width=None):
        """Cell values along the inward normal from surface point p (2-vector), at the given depths (m)."""
        out = np.zeros(len(depths))
        for cells, w in self.cells_of_section(z):
            if w == 0.0:
                continue
            c = self.centres[cells, :2] - p
            inward = np.asarray(normal)  # the mold normal points into the strand
            depth = c @ inward
            lateral = np.abs(c @ np.array([-inward[1], inward[0]]))
            half = width if width is not None else 0.6e-3
            on = np.where((lateral < half) & (depth > -1e-6))[0]
            if len(on) < 2:
                on = np.argsort(lateral)[:8]
            order = np.argsort(depth[on])
            out += w * np.interp(depths, depth[on][order], values[cells[on]][order])
        return out

    def tangential_stress(self, step, normal_of_cell):
        """σ_t of every cell, given one mold normal per cell (n x 2)."""
        s = step["stress"][:]
        t = np.stack([-normal_of_cell[:, 1], normal_of_cell[:, 0]], axis=1)
        return t[:, 0] ** 2 * s[:, 0] + 2 * t[:, 0] * t[:, 1] * s[:, 5] + t[:, 1] ** 2 * s[:, 1]

    def cell_normals(self, step, z=None):
        """The mold normal of the nearest surface node, for every cell (its section's surface)."""
        nodes, _, n = self.surface(step, z)
        c = self.centres[:, :2]
        p = self.X[nodes, :2]
        # nearest surface node per cell (the surface is a few thousand nodes: chunked distance search)
        idx = np.empty(len(c), dtype=int)
        for a in range(0, len(c), 4096):
            d = ((c[a:a + 4096, None, :] - p[None, :, :]) ** 2).sum(axis=2)
            idx[a:a + 4096] = np.argmin(d, axis=1)
        return n[idx]

    def centreline(self, step, z=None):
        """Nodes on x = 0 of one section, outer first: (nodes, depth below the outer surface, m)."""
        nodes = self.plane_nodes(z if z is not None else 0.0)
        nodes = nodes[np.abs(self.X[nodes, 0]) < 1e-9]
        nodes = nodes[np.argsort(-self.X[nodes, 1])]
        return nodes, self.X[nodes[0], 1] - self.X[nodes, 1]


def front_depth(depth, temps, iso):
    """Depth where T first reaches iso, linear between points, m."""
    if temps[0] >= iso:
        return 0.0
    for k in range(1, len(depth)):
        if temps[k] >= iso:
            w = (iso - temps[k - 1]) / (temps[k] - temps[k - 1])
            return depth[k - 1] + w * (depth[k] - depth[k - 1])
    return depth[-1]


def crossing(x, y, level):
    """First x where y (sampled at x) reaches level, linear between samples; x[-1] if it never does."""
    k = int(np.argmax(y >= level)) if np.any(y >= level) else len(x) - 1
    if k == 0 or y[k] == y[k - 1]:
        return x[k]
    return x[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (x[k] - x[k - 1])


def centre_metrics(run, t, z=None):
    """Numbers for the tables: the centreline's surface T, fronts (solidus, f_s = 0.5, liquidus), σ_t profile."""
    _, g = run.step(t)
    nodes, depth = run.centreline(g, z)
    T = g["temperature"][:]
    if run.dim == 3 and z is not None:  # nodes of the two sections around z
        T_line = T[nodes]
    else:
        T_line = T[nodes]
    normals = run.cell_normals(g, z)
    st = run.tangential_stress(g, normals)
    p = run.X[nodes[0], :2]
    d = np.linspace(0.0, 8e-3, 33)
    sig = run.normal_profile(g, st, p, (0.0, -1.0), d, z)
    fl = g["liquid_fraction"][:]
    fl_line = run.normal_profile(g, fl, p, (0.0, -1.0), np.linspace(0, 16e-3, 161), z)
    dd = np.linspace(0, 16e-3, 161)
    half = crossing(dd, fl_line, 0.5)
    return {"surface_T": float(T_line[0]), "solidus_mm": 1e3 * front_depth(depth, T_line, SOLIDUS),
            "fs05_mm": 1e3 * half, "liquidus_mm": 1e3 * front_depth(depth, T_line, LIQUIDUS),
            "depth_mm": 1e3 * d, "sigma_t_MPa": 1e-6 * sig, "line_depth_mm": 1e3 * depth, "line_T": T_line}


def perimeter_metrics(run, t, z=None, depth=0.25e-3):
    """Along the perimeter: arc length, x, surface T, gap, h_g and σ_t at a fixed depth below the surface."""
    _, g = run.step(t)
    nodes, s, n = run.surface(g, z)
    T, gap = g["temperature"][:], g["gap"][:]
    h = g["gap_conductance"][:] if "gap_conductance" in g else np.zeros_like(T)
    st = run.tangential_stress(g, run.cell_normals(g, z))
    sig = np.array([run.normal_profile(g, st, run.X[k, :2], n[i], np.array([depth]), z)[0]
                    for i, k in enumerate(nodes)])
    return {"s_mm": 1e3 * s, "x_mm": 1e3 * run.X[nodes, 0], "T": T[nodes], "gap_um": 1e6 * gap[nodes],
            "h": h[nodes], "sigma_t_MPa": 1e-6 * sig, "wide": n[:, 1] < -0.7}
