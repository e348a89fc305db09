#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Pictures for docs/billet.md from a billet run's CSV (contact_billet_run OUTDIR):
temperature and σy contours at the end, shell thickness against time with s = K√t, and the surface temperature,
gap and contact pressure along the perimeter.  Usage: plot_billet.py OUTDIR [DOCS_DIR]

Until the contact is wired into `meniscus run`, the run tool writes CSV rather than HDF5; the cell file holds the
same cell-centroid values the HDF5 `stress` and `temperature` datasets hold."""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def fit_k(t, s, t_min=2.0):
    """Least-squares K of s = K √t over t ≥ t_min (s in mm, K in mm/√s)."""
    pts = [(math.sqrt(a), b) for a, b in zip(t, s) if a >= t_min and b > 0]
    return sum(x * y for x, y in pts) / sum(x * x for x, _ in pts) if pts else float("nan")


def main():
    out = sys.argv[1]
    docs = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..", "docs")
    cells, hist, per = read(os.path.join(out, "cells.csv")), read(os.path.join(out, "history.csv")), read(
        os.path.join(out, "perimeter.csv"))
    x = [1e3 * v for v in cells["x"]]
    y = [1e3 * v for v in cells["y"]]
    tri = mtri.Triangulation(x, y)
    # Drop the triangles that bridge the liquid pool (longer than 3 mm).
    tri.set_mask([max(math.dist((x[a], y[a]), (x[b], y[b])) for a, b in ((i, j), (j, k), (k, i))) > 3.0
                  for i, j, k in tri.triangles])
    for field, name, label, cmap in (("T", "temperature", "T (°C)", "inferno"),
                                     ("syy", "stress_y", "σy (MPa)", "RdBu_r")):
        vals = [v * (1e-6 if field == "syy" else 1.0) for v in cells[field]]
        fig, ax = plt.subplots(figsize=(6, 5.5))
        if field == "syy":
            lim = max(abs(min(vals)), abs(max(vals)))
            c = ax.tricontourf(tri, vals, levels=21, cmap=cmap, vmin=-lim, vmax=lim)
        else:
            c = ax.tricontourf(tri, vals, levels=21, cmap=cmap)
        fig.colorbar(c, ax=ax, label=label)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_title(f"{label} at t = {hist['t'][-1]:.1f} s (min {min(vals):.2f}, max {max(vals):.2f})")
        fig.tight_layout()
        fig.savefig(os.path.join(docs, f"billet_{name}.png"), dpi=80)
        plt.close(fig)

    t, s_face, s_diag = hist["t"], hist["face_solidus_mm"], hist["diag_solidus_mm"]
    k = fit_k(t, s_face)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, s_face, label=f"face centre, solidus (K = {k:.2f} mm/√s)")
    ax.plot(t, hist["face_liquidus_mm"], "--", label="face centre, liquidus")
    ax.plot(t, s_diag, label="corner diagonal, solidus")
    for kk in (2.5, 3.2):
        ax.plot(t, [kk * math.sqrt(v) for v in t], ":", color="gray")
    ax.text(t[-1], 3.2 * math.sqrt(t[-1]), " K = 3.2", va="center", fontsize=8)
    ax.text(t[-1], 2.5 * math.sqrt(t[-1]), " K = 2.5", va="center", fontsize=8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("shell thickness (mm)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "billet_shell.png"), dpi=80)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, figsize=(6, 7), sharex=True)
    for tt in sorted(set(per["t"])):
        idx = [i for i, v in enumerate(per["t"]) if v == tt]
        arc = [per["arc_mm"][i] for i in idx]
        axes[0].plot(arc, [per["T"][i] for i in idx], label=f"{tt:g} s")
        axes[1].plot(arc, [per["gap_um"][i] for i in idx])
        axes[2].plot(arc, [per["pressure_MPa"][i] for i in idx])
    axes[0].set_ylabel("surface T (°C)")
    axes[1].set_ylabel("gap (µm)")
    axes[2].set_ylabel("contact pressure (MPa)")
    axes[2].set_xlabel("distance along the mold from the x = 0 face centre (mm); corner at the middle")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "billet_perimeter.png"), dpi=80)
    plt.close(fig)
    print(f"K (face centre, t >= 2 s) = {k:.3f} mm/sqrt(s); min/max syy = "
          f"{1e-6 * min(cells['syy']):.3f}/{1e-6 * max(cells['syy']):.3f} MPa")


if __name__ == "__main__":
    main()
