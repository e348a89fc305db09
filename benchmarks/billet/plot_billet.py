#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Pictures and numbers for docs/billet.md from a billet run's results.h5 (meniscus run cases/billet.toml -o DIR):
temperature and σy at the end, shell thickness against time with s = K√t, and the surface temperature, gap and
contact pressure along the perimeter.  Usage: plot_billet.py RUN_DIR [DOCS_DIR]

The run must write the fields temperature, stress, gap and contact_pressure (cases/billet.toml does), at enough
output times for the shell curve (the deck's output.interval = 0.5 s)."""
import math
import os
import sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

SOLIDUS, LIQUIDUS = 1411.79, 1500.7  # °C, the paper's 0.27 %C steel as the solver resolves it (meniscus check)


def isotherm_depth(pos, temps, iso):
    """Depth below the first point where T first reaches iso, linear between points (pos descending), m."""
    if temps[0] >= iso:
        return 0.0
    for k in range(1, len(pos)):
        if temps[k] >= iso:
            w = (iso - temps[k - 1]) / (temps[k] - temps[k - 1])
            return pos[0] - (pos[k - 1] + w * (pos[k] - pos[k - 1]))
    return pos[0] - pos[-1]


def shell_lines(x, y):
    """The face-centre line (x = 0) and the corner diagonal (x = y), outer node first: (nodes, radial position)."""
    face = np.where(np.abs(x) < 1e-12)[0]
    face = face[np.argsort(-y[face])]
    diag = np.where(np.abs(x - y) < 1e-9)[0]
    diag = diag[np.argsort(-x[diag])]
    return (face, y[face]), (diag, np.hypot(x[diag], y[diag]))


def fit_k(t, s, t_min=2.0):
    """Least-squares K of s = K √t over t ≥ t_min (s in mm, K in mm/√s)."""
    pts = [(math.sqrt(a), b) for a, b in zip(t, s) if a >= t_min and b > 0]
    return sum(x * y for x, y in pts) / sum(x * x for x, _ in pts) if pts else float("nan")


def main():
    run = sys.argv[1]
    docs = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..", "docs")
    h5 = h5py.File(os.path.join(run, "results.h5"), "r")
    X = h5["/mesh/coordinates"][:]
    conn = h5["/mesh/connectivity"][:]
    names = sorted(h5["/steps"].keys())
    steps = [(float(h5["/steps"][n].attrs["time"]), h5["/steps"][n]) for n in names]
    x, y = X[:, 0], X[:, 1]
    octant = bool(np.all(y >= x - 1e-9))  # cases/billet.toml: y >= x; the quarter has both octants
    quads = np.vstack([conn[:, [0, 1, 2]], conn[:, [0, 2, 3]]])
    if octant:  # draw the quarter: the octant and its mirror image about x = y
        n = len(x)
        tri = mtri.Triangulation(1e3 * np.concatenate([x, y]), 1e3 * np.concatenate([y, x]),
                                 np.vstack([quads, quads[:, ::-1] + n]))
    else:
        tri = mtri.Triangulation(1e3 * x, 1e3 * y, quads)
    t_end, last = steps[-1]

    # Contours at the end: nodal T, cell σy (each quad's two triangles carry its value).
    T = last["temperature"][:]
    syy = 1e-6 * last["stress"][:, 1]
    sxx = 1e-6 * last["stress"][:, 0]
    # The mirror image of σy is σx (x and y swap).
    T_draw = np.concatenate([T, T]) if octant else T
    faces = np.concatenate([syy, syy, sxx, sxx]) if octant else np.concatenate([syy, syy])
    for name, label, kw in (("temperature", "T (°C)", dict(C=T_draw, cmap="inferno")),
                            ("stress_y", "σy (MPa)", dict(facecolors=faces, cmap="RdBu_r"))):
        fig, ax = plt.subplots(figsize=(6, 5.5))
        vals = kw.get("C", faces)
        if name == "stress_y":
            lim = float(np.max(np.abs(faces)))
            c = ax.tripcolor(tri, vmin=-lim, vmax=lim, **kw)
        else:
            c = ax.tricontourf(tri, T_draw, levels=21, cmap="inferno")
        fig.colorbar(c, ax=ax, label=label)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_title(f"{label} at t = {t_end:.1f} s (min {np.min(vals):.2f}, max {np.max(vals):.2f})")
        fig.tight_layout()
        fig.savefig(os.path.join(docs, f"billet_{name}.png"), dpi=80)
        plt.close(fig)

    # Shell thickness: the face-centre line (x = 0, outer first) and the corner diagonal (x = y).
    (face, rf), (diag, rd) = shell_lines(x, y)
    t = [tt for tt, _ in steps]
    s_sol = [1e3 * isotherm_depth(rf, g["temperature"][:][face], SOLIDUS) for _, g in steps]
    s_liq = [1e3 * isotherm_depth(rf, g["temperature"][:][face], LIQUIDUS) for _, g in steps]
    s_diag = [1e3 * isotherm_depth(rd, g["temperature"][:][diag], SOLIDUS) for _, g in steps]
    k = fit_k(t, s_sol)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, s_sol, label=f"face centre, solidus (K = {k:.2f} mm/√s)")
    ax.plot(t, s_liq, "--", label="face centre, liquidus")
    ax.plot(t, s_diag, label="corner diagonal, solidus")
    for kk in (2.5, 3.2):
        ax.plot(t, [kk * math.sqrt(v) for v in t], ":", color="gray")
        ax.text(t[-1], kk * math.sqrt(t[-1]), f" K = {kk}", va="center", fontsize=8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("shell thickness (mm)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "billet_shell.png"), dpi=80)
    plt.close(fig)

    # Perimeter: the contact nodes (non-zero gap or pressure), ordered from the x = 0 face round the corner.
    g_end = last["gap"][:]
    side = np.where((g_end != 0.0) | (last["contact_pressure"][:] != 0.0))[0]
    side = side[np.argsort(x[side] - y[side])]
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x[side]), np.diff(y[side])))])
    fig, axes = plt.subplots(3, 1, figsize=(6, 7), sharex=True)
    shown = [s for s in steps if any(abs(s[0] - v) < 1e-6 for v in (1.0, 5.0, 10.0, 17.0))] or [steps[-1]]
    for tt, g in shown:
        axes[0].plot(1e3 * arc, g["temperature"][:][side], label=f"{tt:g} s")
        axes[1].plot(1e3 * arc, 1e6 * g["gap"][:][side])
        axes[2].plot(1e3 * arc, 1e-6 * g["contact_pressure"][:][side])
    axes[0].set_ylabel("surface T (°C)")
    axes[1].set_ylabel("gap (µm)")
    axes[2].set_ylabel("contact pressure (MPa)")
    axes[2].set_xlabel("arc length from the x = 0 face centre (mm)" + ("; corner at the end" if octant else "; corner in the middle"))
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "billet_perimeter.png"), dpi=80)
    plt.close(fig)

    # Numbers for the doc.
    Ts, gs, ps = T[side], g_end[side], last["contact_pressure"][:][side]
    half = arc[-1] if octant else arc[-1] / 2  # the corner (the diagonal)
    face_part = arc < half
    hot = int(np.argmax(np.where(np.abs(arc - half) > 2e-3, Ts, -1e9)))  # hottest surface point off the corner arc
    force_face = float(np.trapz(np.where(face_part, ps, 0.0), arc))
    key = {(round(a * 1e8), round(b * 1e8)): i for i, (a, b) in enumerate(zip(x, y))}
    mirror = [key.get((round(b * 1e8), round(a * 1e8))) for a, b in zip(x, y)]
    asym = max((abs(T[i] - T[j]) for i, j in enumerate(mirror) if j is not None), default=0.0)
    at = {round(tt, 6): (a, b, c) for tt, a, b, c in zip(t, s_sol, s_liq, s_diag)}
    print(f"solidus depth 5/10/17 s: {at.get(5.0, (0,))[0]:.2f} / {at.get(10.0, (0,))[0]:.2f} / "
          f"{s_sol[-1]:.2f} mm; K fit (t >= 2 s) {k:.3f}, at end {s_sol[-1] / math.sqrt(t_end):.3f} mm/sqrt(s)")
    print(f"liquidus depth at end {s_liq[-1]:.2f} mm (K {s_liq[-1] / math.sqrt(t_end):.2f}); "
          f"diagonal solidus {s_diag[-1]:.2f} mm; face-centre surface T {T[face[0]]:.0f} C")
    print(f"hot spot {Ts[hot]:.0f} C at {1e3 * abs(arc[hot] - half):.1f} mm from the corner, gap {1e6 * gs[hot]:.0f} um;"
          f" largest gap {1e6 * gs.max():.0f} um at {1e3 * abs(arc[int(np.argmax(gs))] - half):.1f} mm from the corner")
    print(f"mold force on the x = 0 .. corner face {force_face:.0f} N/m; syy min/max over the quarter {faces.min():.2f} / "
          f"{faces.max():.2f} MPa" + ("" if octant else f"; diagonal asymmetry of T {asym:.2e} C"))


if __name__ == "__main__":
    main()
