#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Billet studies for docs/billet.md: the mesh convergence of the stress profiles at fixed depths, and the sweep of
the contact conductance h0 against the paper's Figure 8 and the billet shell law.

  billet_study.py mesh  MENISCUS OUT_DIR [key=value ...]   # the meshes of LEVELS, one run at a time (nice)
  billet_study.py h0    MENISCUS OUT_DIR [key=value ...]   # h0 = 2.0 ... 3.0 kW/m² K on the deck's mesh
  billet_study.py report OUT_DIR [DOCS_DIR]                # tables, CSV and pictures from runs already made

A run whose OUT_DIR/<name>/summary.json exists is not repeated. Stresses are compared on lines, at fixed depths
below the mold surface (a cell average at the surface moves with the cell size): the face centre (x = 0) and the
off-corner line x = a − 15 mm, tangential stress σx (the top face's tangent), interpolated linearly between cell
centres. Shell fronts at the face centre: solidus, f_s = 0.5 (liquid fraction ½) and liquidus."""
import json
import math
import os
import resource
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, HERE)
from plot_billet import LIQUIDUS, SOLIDUS, fit_k, isotherm_depth, shell_lines  # noqa: E402

A = 0.06  # half width, m
# name, (h_mold, h_liquid, h_t) in mm, step factor r: the schedule's values times r keep the mass-scaling ratio
# (ρ_s/ρ ∝ (Δt/h)²) and so the inertia of the default mesh's schedule, which passes the step-halving test.
# 7400 is the paper's size (its 7686-cell octant).
LEVELS = [("1500", (0.5, 1.2, 1.0), 1.0), ("3100", (0.35, 0.84, 0.7), 0.7), ("7400", (0.25, 0.6, 0.4), 0.5),
          ("15100", (0.175, 0.42, 0.28), 0.35)]
SCHEDULE_T = [0.0, 1.0, 2.0, 3.0, 4.0]
SCHEDULE_DT = [3.5e-5, 3.5e-5, 1.0e-4, 2.0e-4, 4.0e-4]
H0 = [2000.0, 2250.0, 2500.0, 2750.0, 3000.0]
DEPTHS_MM = [0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
LINES = (("face centre", 0.0), ("off-corner", A - 0.015))
K_LAW = (2.5, 3.2)  # billet shell law s = K √t, mm/√s


def run(exe, out, sets):
    """One run (skipped when done); returns (summary, CPU seconds of this run or None when it was not run)."""
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f), None
    cmd = ["nice", exe, "run", os.path.join(ROOT, "cases", "billet.toml"), "-q", "-o", out]
    for s in sets:
        cmd += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    uptime = open("/proc/loadavg").read().split()[:3]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(out, "cpu.json"), "w") as f:
        json.dump({"cpu_user_s": cpu, "loadavg_before": uptime, "loadavg_after": open("/proc/loadavg").read().split()[:3]}, f)
    print(f"{out}: {s['steps']} steps, {s['elements']} cells, {cpu:.1f} s CPU, load {' '.join(uptime)}", flush=True)
    return s, cpu


def schedule(r):
    return "time.target_dt={t=[%s],value=[%s]}" % (",".join(repr(t) for t in SCHEDULE_T),
                                                  ",".join(repr(r * v) for v in SCHEDULE_DT))


def mesh_sets(h):
    return [f"mesh.parameters.h_mold={h[0] * 1e-3!r}", f"mesh.parameters.h_liquid={h[1] * 1e-3!r}",
            f"mesh.parameters.h_t={h[2] * 1e-3!r}"]


def load(run_dir):
    h5 = h5py.File(os.path.join(run_dir, "results.h5"), "r")
    steps = sorted(((float(g.attrs["time"]), g) for g in (h5["/steps"][n] for n in h5["/steps"])), key=lambda p: p[0])
    return h5["/mesh/coordinates"][:], h5["/mesh/connectivity"][:], steps


def column_profile(X, conn, values, x0, depths):
    """Values of cells crossed by the line x = x0 (top arm, y > x), linear in depth between cell centres."""
    cx = X[conn, 0].mean(axis=1)
    cy = X[conn, 1].mean(axis=1)
    xmin, xmax = X[conn, 0].min(axis=1), X[conn, 0].max(axis=1)
    on = np.where((xmin <= x0 + 1e-12) & (xmax > x0 - 1e-12) & (cy > cx))[0]
    if x0 == 0.0:
        on = np.where((xmin <= 1e-12) & (cy > cx))[0]
    d = A - cy[on]
    order = np.argsort(d)
    return np.interp(depths, d[order], values[on][order])


def fronts(X, conn, step):
    """Face-centre solidus, f_s = 0.5 and liquidus depths, mm."""
    x, y = X[:, 0], X[:, 1]
    (face, rf), _ = shell_lines(x, y)
    T = step["temperature"][:][face]
    fl = step["liquid_fraction"][:]
    cx, cy = X[conn, 0].mean(axis=1), X[conn, 1].mean(axis=1)
    col = np.where((X[conn, 0].min(axis=1) <= 1e-12) & (cy > cx))[0]
    d = A - cy[col]
    order = np.argsort(d)
    dd, ff = d[order], fl[col][order]
    k = int(np.argmax(ff >= 0.5)) if np.any(ff >= 0.5) else len(ff) - 1
    half = dd[k] if k == 0 else dd[k - 1] + (0.5 - ff[k - 1]) / (ff[k] - ff[k - 1]) * (dd[k] - dd[k - 1])
    return 1e3 * isotherm_depth(rf, T, SOLIDUS), 1e3 * half, 1e3 * isotherm_depth(rf, T, LIQUIDUS)


def analyse(run_dir):
    X, conn, steps = load(run_dir)
    t_end, last = steps[-1]
    sxx = 1e-6 * last["stress"][:, 0]
    syy = 1e-6 * last["stress"][:, 1]
    prof = {name: column_profile(X, conn, sxx, x0, 1e-3 * np.array(DEPTHS_MM)) for name, x0 in LINES}
    ts, fr = [], []
    for t, g in steps:
        if t >= 2.0 - 1e-9:
            ts.append(t)
            fr.append(fronts(X, conn, g))
    fr = np.array(fr)
    ks = [fit_k(ts, list(fr[:, i])) for i in range(3)]
    return {"cells": len(conn), "profiles": prof, "min": float(min(sxx.min(), syy.min())),
            "max": float(max(sxx.max(), syy.max())), "fronts_end": fr[-1].tolist(), "K": ks, "t_end": t_end}


def cpu_of(run_dir):
    try:
        with open(os.path.join(run_dir, "cpu.json")) as f:
            return json.load(f)["cpu_user_s"]
    except OSError:
        return float("nan")


def report(out, docs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = []
    mesh_runs = [(n, os.path.join(out, "mesh", n)) for n, _, _ in LEVELS if
                 os.path.exists(os.path.join(out, "mesh", n, "summary.json"))]
    if mesh_runs:
        res = {n: analyse(d) for n, d in mesh_runs}
        ref = res[mesh_runs[-1][0]]
        fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
        print("\nmesh convergence (tangential σx at 17 s on lines, at fixed depths; reference: the finest mesh)")
        for n, d in mesh_runs:
            r = res[n]
            errs = {ln: float(np.max(np.abs(r["profiles"][ln] - ref["profiles"][ln]))) for ln, _ in LINES}
            rows.append([n, r["cells"], errs["face centre"], errs["off-corner"], r["min"], r["max"], *r["fronts_end"],
                         cpu_of(d)])
            print(f"  {n:>6}: {r['cells']} cells, max |Δσ| face {errs['face centre']:.3f} MPa, off-corner "
                  f"{errs['off-corner']:.3f} MPa; cell extremes {r['min']:.2f} / {r['max']:.2f} MPa; fronts "
                  f"{r['fronts_end'][0]:.2f} / {r['fronts_end'][1]:.2f} / {r['fronts_end'][2]:.2f} mm; CPU {cpu_of(d):.0f} s")
            for ax, (ln, _) in zip(axes, LINES):
                ax.plot(DEPTHS_MM, r["profiles"][ln], "o-", ms=3, label=f"{r['cells']} cells")
        for ax, (ln, _) in zip(axes, LINES):
            ax.set_title(f"{ln}: σx at 17 s")
            ax.set_xlabel("depth below the mold surface (mm)")
            ax.axhline(0, color="gray", lw=0.5)
        axes[0].set_ylabel("tangential stress (MPa)")
        axes[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(docs, "billet_mesh_convergence.png"), dpi=80)
        plt.close(fig)
        with open(os.path.join(docs, "billet_mesh_convergence.csv"), "w") as f:
            f.write("mesh,cells,max_dsigma_face_MPa,max_dsigma_offcorner_MPa,sigma_min_MPa,sigma_max_MPa,"
                    "solidus_mm,fs05_mm,liquidus_mm,cpu_s\n")
            for r in rows:
                f.write(",".join(str(v) if isinstance(v, (int, str)) else f"{v:.4g}" for v in r) + "\n")
    h0_runs = [(h, os.path.join(out, "h0", f"{int(h)}")) for h in H0 if
               os.path.exists(os.path.join(out, "h0", f"{int(h)}", "summary.json"))]
    if h0_runs:
        res = [(h, analyse(d)) for h, d in h0_runs]
        print("\nh0 sweep (17 s): σ extremes against Figure 8 (-3.6 / +1.75 MPa), K of s = K √t (t ≥ 2 s) "
              f"against the billet law {K_LAW[0]}-{K_LAW[1]} mm/√s")
        with open(os.path.join(docs, "billet_h0.csv"), "w") as f:
            f.write("h0_W_m2K,sigma_min_MPa,sigma_max_MPa,K_solidus,K_fs05,K_liquidus,solidus_mm,fs05_mm,liquidus_mm,"
                    "K17_solidus,K17_fs05,K17_liquidus\n")
            for h, r in res:
                k17 = [v / math.sqrt(r["t_end"]) for v in r["fronts_end"]]
                f.write(f"{h:.0f},{r['min']:.3f},{r['max']:.3f},{r['K'][0]:.3f},{r['K'][1]:.3f},{r['K'][2]:.3f},"
                        f"{r['fronts_end'][0]:.3f},{r['fronts_end'][1]:.3f},{r['fronts_end'][2]:.3f},"
                        f"{k17[0]:.3f},{k17[1]:.3f},{k17[2]:.3f}\n")
                print(f"  h0 {h:.0f}: σ {r['min']:.2f} / {r['max']:.2f} MPa; K (fit t ≥ 2 s) solidus {r['K'][0]:.2f}, "
                      f"f_s=0.5 {r['K'][1]:.2f}, liquidus {r['K'][2]:.2f}; fronts at 17 s {r['fronts_end'][0]:.2f} / "
                      f"{r['fronts_end'][1]:.2f} / {r['fronts_end'][2]:.2f} mm (K = s/√17: {k17[0]:.2f} / {k17[1]:.2f} / "
                      f"{k17[2]:.2f})")
        hs = [h for h, _ in res]
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        w = 60.0
        axes[0].bar([h - w / 2 for h in hs], [r["min"] for _, r in res], w, label="σ min (surface)")
        axes[0].bar([h + w / 2 for h in hs], [r["max"] for _, r in res], w, label="σ max (tensile island)")
        for v, lab in ((-3.6, "Figure 8: −3.6"), (1.75, "Figure 8: +1.75")):
            axes[0].axhline(v, color="gray", ls=":")
            axes[0].text(hs[-1] + 40, v, lab, fontsize=7, va="bottom", ha="right")
        axes[0].set_xlabel("h0 (W/m² K)")
        axes[0].set_ylabel("stress at 17 s (MPa)")
        axes[0].legend(fontsize=8)
        for i, lab in enumerate(("solidus", "f_s = 0.5", "liquidus")):
            axes[1].bar([h + (i - 1) * w for h in hs], [r["K"][i] for _, r in res], w, label=lab)
        axes[1].axhspan(*K_LAW, color="gray", alpha=0.2, label="billet law K")
        axes[1].set_xlabel("h0 (W/m² K)")
        axes[1].set_ylabel("K of s = K √t (mm/√s)")
        axes[1].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(docs, "billet_h0.png"), dpi=80)
        plt.close(fig)


def main():
    mode = sys.argv[1]
    if mode == "report":
        out = sys.argv[2]
        report(out, sys.argv[3] if len(sys.argv) > 3 else os.path.join(ROOT, "docs"))
        return
    exe, out, extra = sys.argv[2], sys.argv[3], sys.argv[4:]
    if mode == "mesh":
        for name, h, r in LEVELS:
            run(exe, os.path.join(out, "mesh", name), mesh_sets(h) + [schedule(r)] + extra)
    elif mode == "h0":
        for h0 in H0:
            run(exe, os.path.join(out, "h0", f"{int(h0)}"), [f"contact[0].h0={h0!r}"] + extra)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
