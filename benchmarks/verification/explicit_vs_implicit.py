#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Explicit against implicit on Weiner–Boley 2D (docs/explicit-vs-implicit.md): cases/weiner_boley_2d.toml
# (explicit, mass-scaled to a target step) and cases/weiner_boley_2d_implicit.toml (backward Euler, Newton, steps
# grown up to max_dt) over cell sizes and steps, each run to 21 s with outputs at 5 s and 21 s, one at a time on
# one core. Records CPU time (user + system of the run, getrusage of the child), peak RSS, steps, Newton
# iterations, cut-backs, the errors against the semi-analytical solution (the criteria of docs/verification.md,
# worst of 5 s and 21 s, wb_metrics.py), and each implicit run's difference from the explicit run on the same
# mesh at the smallest target step. Runs that fail or are refused are rows with their cause.
# Writes docs/explicit_vs_implicit.csv and docs/explicit_vs_implicit.png (RMS stress error against CPU time, both
# methods, each method's Pareto front).
#
#   /usr/bin/python3 benchmarks/verification/explicit_vs_implicit.py --meniscus build/meniscus
import argparse
import os
import resource
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wb_metrics as wm  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
# (method, h mm, step s, extra overrides): explicit steps are target_dt, implicit ones max_dt.
RUNS = [("explicit", 0.1, 1e-4, []), ("explicit", 0.1, 5e-4, []), ("explicit", 0.1, 1e-3, []),
        ("explicit", 0.1, 1e-2, []), ("explicit", 0.2, 1e-4, []), ("explicit", 0.2, 1e-3, []),
        ("explicit", 0.1, 1e-5, ["time.target_dt=0", "time.fixed_dt=1e-5"]),  # no mass scaling, far above the limit
        ("implicit", 0.2, 0.02, []), ("implicit", 0.2, 0.05, []), ("implicit", 0.2, 0.1, []),
        ("implicit", 0.1, 0.01, []), ("implicit", 0.1, 0.02, []), ("implicit", 0.1, 0.05, []),
        ("implicit", 0.1, 0.1, []), ("implicit", 0.1, 0.2, []), ("implicit", 0.1, 0.5, []),
        ("implicit", 0.05, 0.05, []),
        ("implicit", 0.1, 0.05, ["time.max_iterations=2"])]  # Newton allowed two iterations a step
COLUMNS = ["method", "h_mm", "step_s", "extra", "status", "cpu_s", "wall_s", "peak_rss_mb", "steps",
           "newton_iterations", "heat_iterations", "cutbacks", "max_T_error_C", "rms_stress_error_pct",
           "peak_error_pct", "surface_error_pct", "passes", "max_dT_vs_explicit_C", "max_dsy_vs_explicit_pct"]


def fields(h5file, step):
    with h5py.File(h5file, "r") as f:
        g = f["/steps/%06d" % step]
        return g["temperature"][:], g["stress"][:, 1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--meniscus", default=os.path.join(ROOT, "build", "meniscus"))
    ap.add_argument("--end", type=float, default=21.0)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs"))
    a = ap.parse_args()
    decks = {"explicit": os.path.join(ROOT, "cases", "weiner_boley_2d.toml"),
             "implicit": os.path.join(ROOT, "cases", "weiner_boley_2d_implicit.toml")}
    rows, keep = [], tempfile.TemporaryDirectory()
    reference_runs = {}  # h → results.h5 of the explicit run at the smallest target step
    for method, h, dt, extra in RUNS:
        row = {c: "" for c in COLUMNS}
        row.update(method=method, h_mm=h, step_s=dt, extra=" ".join(extra))
        d = os.path.join(keep.name, "%s_%g_%g_%d" % (method, h, dt, len(rows)))
        step_key = "time.target_dt" if method == "explicit" else "time.max_dt"
        over = [f"mesh.parameters.h={h * 1e-3!r}", f"{step_key}={dt!r}", f"time.end={a.end!r}",
                "output.times=[5.0, %r]" % a.end] + extra
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        s = wm.run_case(a.meniscus, decks[method], d, over)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        row["status"] = s["status"]
        row["cpu_s"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        if s["status"] == "completed":
            h5 = os.path.join(d, "results.h5")
            ms = [wm.step_metrics(a.meniscus, h5, k) for k in (1, 2)]  # 0: t = 0
            row.update(wall_s=s["wall_s"], peak_rss_mb=s["peak_rss_mb"], steps=s["steps"],
                       newton_iterations=s.get("newton_iterations", ""), heat_iterations=s.get("heat_iterations", ""),
                       cutbacks=s.get("cutbacks", ""), max_T_error_C=max(m["max_T_error_C"] for m in ms),
                       rms_stress_error_pct=100 * max(m["rms_rel"] for m in ms),
                       peak_error_pct=100 * max(max(m["peak_y_rel"], m["peak_z_rel"]) for m in ms),
                       surface_error_pct=100 * max(max(m["surface_y_rel"], m["surface_z_rel"]) for m in ms),
                       passes="yes" if all(wm.passes(m) for m in ms) else "no")
            if method == "explicit" and not extra and h not in reference_runs:
                reference_runs[h] = h5
            if method == "implicit" and h in reference_runs:
                dT, ds = 0.0, 0.0
                for k in (1, 2):
                    Ti, si = fields(h5, k)
                    Te, se = fields(reference_runs[h], k)
                    dT = max(dT, float(np.max(np.abs(Ti - Te))))
                    ds = max(ds, float(np.max(np.abs(si - se))) / wm.PEAK_TENSION)
                row.update(max_dT_vs_explicit_C=dT, max_dsy_vs_explicit_pct=100 * ds)
        rows.append(row)
        print({k: row[k] for k in COLUMNS}, flush=True)
    wm.write_csv(os.path.join(a.out, "explicit_vs_implicit.csv"), rows, COLUMNS)
    plot(rows, os.path.join(a.out, "explicit_vs_implicit.png"))


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed" and not r["extra"]]
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for method, marker, colour in (("explicit", "o", "C0"), ("implicit", "s", "C3")):
        pts = sorted((r["cpu_s"], r["rms_stress_error_pct"], r["h_mm"], r["step_s"]) for r in done
                     if r["method"] == method)
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], marker=marker, color=colour, label=method)
        for c, e, h, dt in pts:
            ax.annotate("%g mm, %g s" % (h, dt), (c, e), textcoords="offset points", xytext=(4, 3), fontsize=6)
        pareto, best = [], float("inf")  # no other run of the method is both cheaper and more accurate
        for c, e, _, _ in pts:
            if e < best:
                pareto.append((c, e))
                best = e
        ax.plot([p[0] for p in pareto], [p[1] for p in pareto], "--", color=colour, lw=1.2,
                label=method + " Pareto front")
    ax.axhline(5.0, color="k", lw=0.8, ls=":", label="5 % RMS criterion")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU time to 21 s, s (one core, user + system)")
    ax.set_ylabel("RMS stress error over the solid, % of peak (worst of 5 s, 21 s)")
    ax.set_title("Weiner–Boley 2D, explicit against implicit: labels are cell size, step")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
