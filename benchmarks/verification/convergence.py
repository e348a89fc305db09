#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Mesh-refinement study on cases/weiner_boley_2d.toml (docs/verification.md, "Mesh refinement"): cell sizes
# 0.4 … 0.0125 mm at a FIXED mass-scaling ratio. The added mass makes the stable step equal the target, so the
# scaled density is ρ_eff ∝ (target_dt / h)²; holding target_dt ∝ h holds ρ_eff, hence the inertia of the shell
# (the dynamic error), the same on every mesh, and what changes with h is the spatial error alone.
#   target_dt(h) = ratio × h / 0.1 mm, ratio in --ratios (default 1e-4 s and 2e-5 s per 0.1 mm)
# Errors at --end (default 2 s, front 4.85 mm; the plate is cut to 16 mm, which moves nothing measurable:
# the liquid 16 mm from the chill face is within 3e-3 K of T0 at 2 s):
#   T_rms_solid / T_rms_liquid  RMS of T − T_ref at nodes, solid x < s − 2h and liquid s + 2h < x < 2s (the cells
#                               holding and touching the front are left out; their error is the front staircase)
#   T_rms_bulk                  the same over the solid nodes more than 0.5 mm behind the front
#   T_node                      |T − T_ref| at the node x = 2.0 mm (ξ = 0.41, a node of every mesh)
#   front_T                     |s_FE − s| with s_FE where the nodal T crosses T_m (linear between nodes)
#   front_H                     |s_FE − s| with s_FE the solidified depth from the nodal latent heat
#   sigma_rms                   RMS over centroids behind the front of σy, σz − σ_ref (max of the two), % of peak
# and the same against the finest run of the series (nodes are nested; the finest centroid profile is
# interpolated linearly to the coarse centroids), which removes the part of the error every run shares.
# Writes docs/convergence.csv and docs/convergence.png. Runs are serial (one core) and cached in --cache.
#
#   /usr/bin/python3 benchmarks/verification/convergence.py --meniscus build-wb/meniscus
import argparse
import json
import os
import shutil
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wb_metrics as wm  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
CELLS_MM = [0.4, 0.2, 0.1, 0.05, 0.025, 0.0125]
T_MELT = 1494.4
NODE_X = 2.0e-3  # m
BULK_GAP = 0.5e-3  # m: "bulk" solid nodes lie farther than this behind the front (beyond the staircase band)
COLUMNS = ["ratio_s_per_0.1mm", "h_mm", "target_dt_s", "steps", "wall_s", "max_ke_se", "T_rms_solid_C",
           "T_rms_bulk_C", "T_rms_liquid_C", "T_node_C", "front_T_um", "front_H_um", "sigma_rms_pct",
           "T_rms_solid_vs_fine_C", "T_rms_bulk_vs_fine_C", "T_node_vs_fine_C", "front_T_vs_fine_um", "front_H_vs_fine_um",
           "sigma_rms_vs_fine_pct"]


def run(meniscus, h_mm, target, end, length, cache):
    """Runs one mesh (or loads it from the cache); returns node x, T, centroid x, σy, σz and the summary."""
    tag = "h%g_dt%g_t%g_L%g" % (h_mm, target, end, length)
    npz = os.path.join(cache, tag + ".npz")
    if not os.path.exists(npz):
        d = os.path.join(cache, tag)
        n = int(round(length / (h_mm * 1e-3))) + 1
        s = wm.run_case(meniscus, os.path.join(ROOT, "cases", "weiner_boley_2d.toml"), d,
                        [f"mesh.parameters.h={h_mm * 1e-3!r}", f"mesh.parameters.L={length!r}",
                         f"time.target_dt={target!r}", f"time.end={end!r}", f"output.times=[{end!r}]",
                         f"output.probe[0].end=[{length!r}, 0.0, 0.0]", f"output.probe[0].points={n}"])
        if s.get("status") != "completed":
            raise RuntimeError(f"{tag}: {s.get('status')}")
        with h5py.File(os.path.join(d, "results.h5"), "r") as f:
            xyz = f["/mesh/coordinates"][:]
            conn = f["/mesh/connectivity"][:]
            g = f["/steps/000001"]  # the output at `end` (000000 is the state at t = 0)
            T = g["temperature"][:]
            sig = g["stress"][:]
            t = float(g.attrs["time"])
        # nodes: the strip is one cell high, so keep y = 0 (the y = h row is the same by symmetry)
        bottom = np.abs(xyz[:, 1]) < 1e-12
        xn, Tn = xyz[bottom, 0], T[bottom]
        o = np.argsort(xn)
        xc = xyz[conn, 0].mean(axis=1)
        oc = np.argsort(xc)
        np.savez(npz, xn=xn[o], Tn=Tn[o], xc=xc[oc], sy=sig[oc, 1], sz=sig[oc, 2], time=t,
                 summary=json.dumps(s))
        shutil.rmtree(d)
    z = np.load(npz)
    return {k: z[k] for k in ("xn", "Tn", "xc", "sy", "sz")} | {"time": float(z["time"]),
                                                                 "summary": json.loads(str(z["summary"]))}


def front_fe(xn, Tn):
    i = int(np.argmax(Tn >= T_MELT))
    return xn[i - 1] + (xn[i] - xn[i - 1]) * (T_MELT - Tn[i - 1]) / (Tn[i] - Tn[i - 1])


def front_enthalpy(xn, Tn):
    """Solidified depth from the nodal latent heat: Σ w_i (1 − f_l(T_i)), lumped weights h (h/2 at the ends),
    f_l linear over the deck's mushy range 1494.35–1494.45 °C."""
    w = np.gradient(xn) * 1.0
    w[0], w[-1] = 0.5 * (xn[1] - xn[0]), 0.5 * (xn[-1] - xn[-2])
    fl = np.clip((Tn - 1494.35) / 0.1, 0.0, 1.0)
    return float(np.sum(w * (1.0 - fl)))


def errors(meniscus, r, h, fine=None):
    """Error measures of run r (cell size h, m) against the reference, or against the finer run `fine`."""
    s = wm.front_position(r["time"])
    xn, xc = r["xn"], r["xc"]
    if fine is None:
        xr, Tr, sr = wm.reference(meniscus, r["time"])
        T_ref = np.interp(xn, xr, Tr)
        s_T = s_H = s
        sy_ref = sz_ref = np.interp(xc, xr, sr)
    else:
        T_ref = np.interp(xn, fine["xn"], fine["Tn"])  # nested nodes: exact values of the finer run
        s_T, s_H = front_fe(fine["xn"], fine["Tn"]), front_enthalpy(fine["xn"], fine["Tn"])
        sy_ref = np.interp(xc, fine["xc"], fine["sy"])
        sz_ref = np.interp(xc, fine["xc"], fine["sz"])
    e = r["Tn"] - T_ref
    solid_n = xn < s - 2 * h
    liquid_n = (xn > s + 2 * h) & (xn < 2 * s)
    solid_c = xc < s
    k = int(np.argmin(np.abs(xn - NODE_X)))
    rms = lambda a: float(np.sqrt(np.mean(a ** 2)))  # noqa: E731
    bulk_n = xn < s - BULK_GAP
    return {"T_rms_solid_C": rms(e[solid_n]), "T_rms_bulk_C": rms(e[bulk_n]), "T_rms_liquid_C": rms(e[liquid_n]), "T_node_C": abs(float(e[k])),
            "front_T_um": abs(front_fe(xn, r["Tn"]) - s_T) * 1e6,
            "front_H_um": abs(front_enthalpy(xn, r["Tn"]) - s_H) * 1e6,
            "sigma_rms_pct": 100 * max(rms(r["sy"][solid_c] - sy_ref[solid_c]),
                                       rms(r["sz"][solid_c] - sz_ref[solid_c])) / wm.PEAK_TENSION}


def orders(hs, es):
    """Pairwise orders log(e_i/e_{i+1}) / log(h_i/h_{i+1}) and the least-squares slope over all points."""
    hs, es = np.asarray(hs), np.asarray(es)
    pair = np.log(es[:-1] / es[1:]) / np.log(hs[:-1] / hs[1:])
    fit = np.polyfit(np.log(hs), np.log(es), 1)[0]
    return pair, fit


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--meniscus", default=os.path.join(ROOT, "build-wb", "meniscus"))
    ap.add_argument("--end", type=float, default=2.0)
    ap.add_argument("--length", type=float, default=0.016, help="plate thickness, m")
    ap.add_argument("--ratios", type=float, nargs="+", default=[1e-4, 2e-5], help="target_dt at 0.1 mm, s")
    ap.add_argument("--cells", type=float, nargs="+", default=CELLS_MM, help="cell sizes, mm (finest last)")
    ap.add_argument("--cache", default="/tmp/wb_convergence")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs"))
    a = ap.parse_args()
    os.makedirs(a.cache, exist_ok=True)
    rows = []
    for ratio in a.ratios:
        runs = [run(a.meniscus, h, ratio * h / 0.1, a.end, a.length, a.cache) for h in a.cells]
        finest = runs[-1]
        for h, r in zip(a.cells, runs):
            row = {"ratio_s_per_0.1mm": ratio, "h_mm": h, "target_dt_s": ratio * h / 0.1,
                   "steps": r["summary"]["steps"], "wall_s": r["summary"]["wall_s"],
                   "max_ke_se": r["summary"]["max_kinetic_to_strain_energy_ratio"]}
            row.update(errors(a.meniscus, r, h * 1e-3))
            if r is not finest:
                f = errors(a.meniscus, r, h * 1e-3, finest)
            for c in COLUMNS:
                if "_vs_fine" in c:
                    plain = c.replace("_vs_fine", "")
                    row[c] = f[plain] if r is not finest else ""
            rows.append(row)
            print({c: row[c] for c in COLUMNS}, flush=True)
        report_orders([r for r in rows if r["ratio_s_per_0.1mm"] == ratio])
    wm.write_csv(os.path.join(a.out, "convergence.csv"), rows, COLUMNS)
    plot(rows, a, os.path.join(a.out, "convergence.png"))


def report_orders(rows):
    print("ratio", rows[0]["ratio_s_per_0.1mm"])
    for col in COLUMNS[6:]:
        pts = [(r["h_mm"], r[col]) for r in rows if r[col] != "" and r[col] > 0]
        if len(pts) > 1:
            pair, fit = orders(*zip(*pts))
            print("  %-22s pairwise %s  fit %.2f" % (col, np.array2string(pair, precision=2), fit))


def plot(rows, a, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    last = a.ratios[-1]

    def curve(ax, ratio, col, style, color, label):
        pts = [(x["h_mm"], x[col]) for x in rows if x["ratio_s_per_0.1mm"] == ratio and x[col] != ""]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], style, color=color, label=label)

    curve(ax1, last, "T_rms_solid_C", "o-", "C0", "RMS solid (x < s − 2h) vs reference")
    curve(ax1, last, "T_rms_bulk_C", "s-", "C1", "RMS solid (x < s − 0.5 mm) vs reference")
    curve(ax1, last, "T_rms_bulk_vs_fine_C", "^--", "C1", "RMS solid (x < s − 0.5 mm) vs finest FE")
    curve(ax1, last, "T_rms_liquid_C", "v-", "C7", "RMS liquid vs reference")
    for ratio, ls in zip(a.ratios, (":", "-")):
        lab = " (dt = %g s × h/0.1 mm)" % ratio
        curve(ax2, ratio, "sigma_rms_pct", "o" + ls, "C3", "vs reference" + lab)
        curve(ax2, ratio, "sigma_rms_vs_fine_pct", "^" + ls, "C4", "vs finest FE" + lab)
    hh = np.array([min(a.cells), max(a.cells)])
    for ax, e1, e2 in ((ax1, 0.5, 0.4), (ax2, 5.0, 3.0)):
        ax.plot(hh, e1 * (hh / 0.4), "k--", lw=0.7, label="order 1")
        ax.plot(hh, e2 * (hh / 0.4) ** 2, "k-.", lw=0.7, label="order 2")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("cell size h, mm")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    ax1.set_ylabel("temperature error, °C")
    ax1.set_title("Temperature, t = %g s, dt = %g s × h/0.1 mm" % (a.end, last), fontsize=9)
    ax2.set_ylabel("RMS σ error over the solid, % of peak tension")
    ax2.set_title("Stress at cell centroids, t = %g s" % a.end, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


if __name__ == "__main__":
    main()
