#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Pictures and numbers for docs/funnel.md from the runs of funnel_study.py (each OUT_DIR/<name>/results.h5):

  plot_funnel.py STUDY_DIR [DOCS_DIR]

Whatever runs exist are used: default (the case), paper (29k cells), refined (110k), halved (the case's step
halved), hex (one layer of hex8 with tied faces), section3d_2d and 3d (the 3D piece and the 2D slice on its
section), and the sensitivities (C0_15, C0_35, Lf_700, Lf_1000, taper_0.6, taper_1.4, h0_1200, h0_2500).
Writes funnel_*.png and funnel_metrics.csv into DOCS_DIR and prints the tables of docs/funnel.md."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import funnel_lines as fl  # noqa: E402

BREAKS_MM = (130.0, 302.5, 475.0)
T_END, T_2D = 5.0, 4.8
ELL, ABOVE_LEADING = 0.1, 0.019
SENSITIVITIES = ["C0_15", "C0_35", "Lf_700", "Lf_1000", "taper_0.6", "taper_1.4", "h0_1200", "h0_2500"]
LABELS = {"default": "default (10.8k cells)", "paper": "paper size (29k)", "refined": "refined (110k)",
          "halved": "default, step halved", "hex": "hex8 layer, tied faces", "section3d_2d": "2D, 3D's section",
          "3d": "3D"}


def load(study, name):
    d = os.path.join(study, name)
    return fl.Run(d) if os.path.exists(os.path.join(d, "summary.json")) else None


def marks(ax):
    for x in BREAKS_MM:
        ax.axvline(x, color="gray", lw=0.6, ls=":")


def overlay(runs, docs, name, t=T_END):
    """Figures 12-15: centreline through the thickness, wide face along x, for every run in `runs`."""
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    for label, run, tt, z in runs:
        c = fl.centre_metrics(run, tt, z)
        p = fl.perimeter_metrics(run, tt, z)
        w = p["wide"]
        axes[0, 0].plot(c["line_depth_mm"], c["line_T"], label=label)
        axes[0, 1].plot(c["depth_mm"], c["sigma_t_MPa"], label=label)
        axes[1, 0].plot(p["x_mm"][w], p["T"][w], label=label)
        axes[1, 1].plot(p["x_mm"][w], p["sigma_t_MPa"][w], label=label)
    axes[0, 0].set(xlabel="depth below the mold surface, centreline (mm)", ylabel="T (°C)", xlim=(0, 17),
                   title="through-thickness temperature (Fig. 12)")
    axes[0, 1].set(xlabel="depth (mm)", ylabel="tangential stress (MPa)", title="through-thickness tangential stress (Fig. 13)")
    axes[1, 0].set(xlabel="distance from the centreline along x (mm)", ylabel="surface T (°C)",
                   title="wide-face surface temperature (Fig. 14)")
    axes[1, 1].set(xlabel="distance from the centreline along x (mm)", ylabel="σ_t at 0.25 mm depth (MPa)",
                   title="wide-face surface tangential stress (Fig. 15)")
    for ax in (axes[1, 0], axes[1, 1]):
        marks(ax)
    axes[0, 1].axhline(0, color="gray", lw=0.5)
    axes[1, 1].axhline(0, color="gray", lw=0.5)
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, name), dpi=80)
    plt.close(fig)


def perimeter_figure(run, docs):
    """Gap, h_g and the shell fronts along the perimeter at 1, 3 and 5 s."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for t in (1.0, 3.0, 5.0):
        p = fl.perimeter_metrics(run, t)
        axes[0].plot(p["s_mm"], p["gap_um"], label=f"{t:g} s")
        axes[1].plot(p["s_mm"], p["h"])
        fr = shell_fronts(run, t)
        # Within a slice thickness of the corner the normal line crosses the other arm: no front drawn there.
        corner = p["s_mm"][np.count_nonzero(p["wide"]) - 1]
        far = np.abs(p["s_mm"] - corner) > 17.0
        axes[2].plot(p["s_mm"], np.where(far, fr[:, 0], np.nan), label=f"solidus {t:g} s")
        axes[2].plot(p["s_mm"], np.where(far, fr[:, 2], np.nan), ":", color=axes[2].lines[-1].get_color())
    for ax in axes:
        marks(ax)
        ax.axvline(corner, color="k", lw=0.6)
    axes[0].set(ylabel="gap (µm)")
    axes[0].legend(fontsize=8)
    axes[1].set(ylabel="h_g (W/m² K)")
    axes[2].set(ylabel="front depth (mm): solidus —, liquidus ⋯", xlabel="perimeter from the centreline (mm); "
                "wide face, corner (black), narrow face")
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "funnel_perimeter.png"), dpi=80)
    plt.close(fig)


def shell_fronts(run, t, z=None):
    """Solidus, f_s = 0.5 and liquidus depth along the inward normal at every surface node, mm."""
    _, g = run.step(t)
    nodes, _, n = run.surface(g, z)
    T = g["temperature"][:]
    fl_cells = g["liquid_fraction"][:]
    d = np.linspace(0.0, 16e-3, 129)
    out = []
    for i, k in enumerate(nodes):
        Tc = run.normal_profile(g, cell_T(run, T), run.X[k, :2], n[i], d, z)
        f = run.normal_profile(g, fl_cells, run.X[k, :2], n[i], d, z)
        half = fl.crossing(d, f, 0.5)
        out.append([1e3 * fl.front_depth(d, Tc, fl.SOLIDUS), 1e3 * half, 1e3 * fl.front_depth(d, Tc, fl.LIQUIDUS)])
    return np.array(out)


_cell_T_cache = {}


def cell_T(run, T):
    key = (id(run), T.ctypes.data)
    if key not in _cell_T_cache:
        _cell_T_cache[key] = T[run.conn].mean(axis=1)
    return _cell_T_cache[key]


def figure_3d(run, docs):
    """Figure 17: the 3D piece's wide-face surface T and axial stress σzz at 5 s over (x, z)."""
    _, g = run.step(T_END)
    n = g["mold_normal"][:]
    T = g["temperature"][:]
    wide = np.where(n[:, 1] < -0.7)[0]
    x, z = 1e3 * run.X[wide, 0], 1e3 * run.X[wide, 2]
    s = g["stress"][:]
    # σzz of the surface cells, at their centres
    cells = np.where(np.isin(run.conn, wide).sum(axis=1) >= 4)[0]
    cx, cz = 1e3 * run.centres[cells, 0], 1e3 * run.centres[cells, 2]
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    a = axes[0].tricontourf(x, z, T[wide], levels=21, cmap="inferno")
    fig.colorbar(a, ax=axes[0], label="surface T (°C)")
    lim = np.percentile(np.abs(1e-6 * s[cells, 2]), 99)
    b = axes[1].tricontourf(cx, cz, 1e-6 * s[cells, 2], levels=np.linspace(-lim, lim, 22), cmap="RdBu_r", extend="both")
    fig.colorbar(b, ax=axes[1], label="σzz of the surface cells (MPa)")
    for ax in axes:
        ax.set_ylabel("z (mm; 100 = leading edge)")
        marks(ax)
    axes[1].set_xlabel("x (mm)")
    axes[0].set_title("3D piece at 5 s: wide face (Fig. 17)")
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "funnel_3d_surface.png"), dpi=80)
    plt.close(fig)


def compare_2d_3d(run2, run3, docs):
    """Figures 18-21: 2D at 4.8 s against the 3D section 19 mm above the leading edge at 5 s; returns the
    largest differences away from the ends (T through the thickness and on the surface, σ_t likewise)."""
    z = ELL - ABOVE_LEADING
    c2, c3 = fl.centre_metrics(run2, T_2D), fl.centre_metrics(run3, T_END, z)
    p2, p3 = fl.perimeter_metrics(run2, T_2D), fl.perimeter_metrics(run3, T_END, z)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    axes[0, 0].plot(c2["line_depth_mm"], c2["line_T"], label="2D, 4.8 s")
    axes[0, 0].plot(c3["line_depth_mm"], c3["line_T"], "--", label="3D, 19 mm above the leading edge, 5 s")
    axes[0, 1].plot(c2["depth_mm"], c2["sigma_t_MPa"])
    axes[0, 1].plot(c3["depth_mm"], c3["sigma_t_MPa"], "--")
    axes[1, 0].plot(p2["s_mm"], p2["T"])
    axes[1, 0].plot(p3["s_mm"], p3["T"], "--")
    axes[1, 1].plot(p2["s_mm"], p2["sigma_t_MPa"])
    axes[1, 1].plot(p3["s_mm"], p3["sigma_t_MPa"], "--")
    axes[0, 0].set(xlabel="depth, centreline (mm)", ylabel="T (°C)", xlim=(0, 17), title="Fig. 18")
    axes[0, 1].set(xlabel="depth, centreline (mm)", ylabel="σ_t (MPa)", title="Fig. 19")
    axes[1, 0].set(xlabel="perimeter (mm)", ylabel="surface T (°C)", title="Fig. 20")
    axes[1, 1].set(xlabel="perimeter (mm)", ylabel="σ_t at 0.25 mm (MPa)", title="Fig. 21")
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "funnel_2d_vs_3d.png"), dpi=80)
    plt.close(fig)
    # Differences on common abscissae.
    d_line = np.linspace(0, 16, 65)
    dT_line = np.max(np.abs(np.interp(d_line, c2["line_depth_mm"], c2["line_T"]) -
                            np.interp(d_line, c3["line_depth_mm"], c3["line_T"])))
    ds_line = np.max(np.abs(c2["sigma_t_MPa"] - c3["sigma_t_MPa"]))
    s = np.linspace(0, min(p2["s_mm"][-1], p3["s_mm"][-1]), 400)
    dT_surf = np.max(np.abs(np.interp(s, p2["s_mm"], p2["T"]) - np.interp(s, p3["s_mm"], p3["T"])))
    ds_surf = np.abs(np.interp(s, p2["s_mm"], p2["sigma_t_MPa"]) - np.interp(s, p3["s_mm"], p3["sigma_t_MPa"]))
    return {"dT_through": dT_line, "dsigma_through": ds_line, "dT_surface": dT_surf,
            "dsigma_surface_max": float(ds_surf.max()), "dsigma_surface_p90": float(np.percentile(ds_surf, 90))}


def metrics(run, t=T_END):
    c = fl.centre_metrics(run, t)
    p = fl.perimeter_metrics(run, t)
    w = p["wide"]
    x = p["x_mm"]
    spike = (x > 420) & (x < 540) & w
    flat = (x < 120) & w
    return {"surface_T_centre": c["surface_T"], "solidus_mm": c["solidus_mm"], "fs05_mm": c["fs05_mm"],
            "liquidus_mm": c["liquidus_mm"], "sigma_t_surface_centre": float(c["sigma_t_MPa"][1]),
            "sigma_t_min_centre": float(c["sigma_t_MPa"].min()), "sigma_t_max_centre": float(c["sigma_t_MPa"].max()),
            "T_funnel_range": float(np.ptp(p["T"][(x > 130) & (x < 475) & w])),
            "gap_max_um": float(p["gap_um"].max()), "gap_max_at_mm": float(p["s_mm"][int(np.argmax(p["gap_um"]))]),
            "T_spike": float(p["T"][spike].max() - np.median(p["T"][flat])) if spike.any() else float("nan"),
            "sigma_spike": float(p["sigma_t_MPa"][spike].max()) if spike.any() else float("nan")}


def main():
    study = sys.argv[1]
    docs = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..", "docs")
    runs = {k: load(study, k) for k in ["default", "paper", "refined", "halved", "hex", "section3d_2d", "3d"] +
            SENSITIVITIES}
    base = runs["default"]
    if base:
        overlay([(LABELS[k], runs[k], T_END, None) for k in ("default", "paper", "refined") if runs[k]], docs,
                "funnel_mesh.png")
        overlay([(LABELS[k], runs[k], T_END, None) for k in ("default", "halved", "hex") if runs[k]], docs,
                "funnel_step_and_hex.png")
        perimeter_figure(base, docs)
    table = []
    with open(os.path.join(docs, "funnel_metrics.csv"), "w") as f:
        keys = None
        for name, run in runs.items():
            if not run or name == "3d":
                continue
            m = metrics(run)
            if keys is None:
                keys = list(m)
                f.write("run," + ",".join(keys) + "\n")
            f.write(name + "," + ",".join(f"{m[k]:.4g}" for k in keys) + "\n")
            table.append((name, m))
    print("| run | surface T (°C) | solidus / f_s=½ / liquidus (mm) | σ_t surface, min, max at the centre (MPa) | "
          "T range 130-475 mm | largest gap (µm at mm) | T spike near 475 (°C) |")
    print("|---|---|---|---|---|---|---|")
    for name, m in table:
        print(f"| {name} | {m['surface_T_centre']:.1f} | {m['solidus_mm']:.2f} / {m['fs05_mm']:.2f} / "
              f"{m['liquidus_mm']:.2f} | {m['sigma_t_surface_centre']:.2f}, {m['sigma_t_min_centre']:.2f}, "
              f"{m['sigma_t_max_centre']:.2f} | {m['T_funnel_range']:.2f} | {m['gap_max_um']:.0f} at "
              f"{m['gap_max_at_mm']:.0f} | {m['T_spike']:.1f} |")
    if runs["3d"]:
        figure_3d(runs["3d"], docs)
        if runs["section3d_2d"]:
            d = compare_2d_3d(runs["section3d_2d"], runs["3d"], docs)
            print("2D (4.8 s) vs 3D (19 mm above the leading edge, 5 s): " +
                  ", ".join(f"{k} {v:.3g}" for k, v in d.items()))


if __name__ == "__main__":
    main()
