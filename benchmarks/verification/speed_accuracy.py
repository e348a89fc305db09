#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Speed versus accuracy on cases/weiner_boley_2d.toml (docs/verification.md, "Speed versus accuracy"):
# cell sizes 0.4 … 0.025 mm × target steps 1e-5 … 1e-2 s, each run to 21 s with one output at 5 s and 21 s.
# Records wall time, ns per element-step, steps, the maximum temperature error (nodes farther than one cell from
# the front) and the RMS stress error over the solid (% of the peak tension), worst of 5 s and 21 s.
# Writes docs/speed_accuracy.csv and docs/speed_accuracy.png (error against wall time, one curve per target step,
# the Pareto front marked). Runs are serial (one core); those above --max-element-steps are skipped and listed.
#
#   /usr/bin/python3 benchmarks/verification/speed_accuracy.py --meniscus build-wb/meniscus
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wb_metrics as wm  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
CELLS_MM = [0.4, 0.2, 0.1, 0.05, 0.025]
TARGETS = [1e-5, 1e-4, 5e-4, 1e-3, 1e-2]
COLUMNS = ["h_mm", "target_dt_s", "status", "wall_s", "ns_per_element_step", "steps", "thermal_substeps",
           "max_ke_se", "max_T_error_C", "rms_stress_error_pct", "peak_error_pct", "passes"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--meniscus", default=os.path.join(ROOT, "build-wb", "meniscus"))
    ap.add_argument("--end", type=float, default=21.0)
    ap.add_argument("--max-element-steps", type=float, default=3.5e8, help="skip runs estimated above this")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs"))
    a = ap.parse_args()
    deck = os.path.join(ROOT, "cases", "weiner_boley_2d.toml")
    rows = []
    for h in CELLS_MM:
        for dt in TARGETS:
            cells = round(30.0 / h)
            estimate = cells * a.end / dt
            row = {c: "" for c in COLUMNS}
            row.update(h_mm=h, target_dt_s=dt)
            if estimate > a.max_element_steps:
                row["status"] = "skipped (%.1e element-steps)" % estimate
                rows.append(row)
                print(h, dt, row["status"], flush=True)
                continue
            with tempfile.TemporaryDirectory() as d:
                s = wm.run_case(a.meniscus, deck, d, [f"mesh.parameters.h={h * 1e-3!r}", f"time.target_dt={dt!r}",
                                                      f"time.end={a.end!r}", "output.times=[5.0, %r]" % a.end])
                row["status"] = s["status"]
                if s["status"] == "completed":
                    ms = [wm.step_metrics(a.meniscus, os.path.join(d, "results.h5"), k) for k in (1, 2)]  # 0: t = 0
                    row.update(wall_s=s["wall_s"], ns_per_element_step=s["ns_per_element_step"], steps=s["steps"],
                               thermal_substeps=s["thermal_substeps"],
                               max_ke_se=s["max_kinetic_to_strain_energy_ratio"],
                               max_T_error_C=max(m["max_T_error_C"] for m in ms),
                               rms_stress_error_pct=100 * max(m["rms_rel"] for m in ms),
                               peak_error_pct=100 * max(max(m["peak_y_rel"], m["peak_z_rel"]) for m in ms),
                               passes="yes" if all(wm.passes(m) for m in ms) else "no")
            rows.append(row)
            print({k: row[k] for k in COLUMNS}, flush=True)
    wm.write_csv(os.path.join(a.out, "speed_accuracy.csv"), rows, COLUMNS)
    plot(rows, os.path.join(a.out, "speed_accuracy.png"))


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "completed"]
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for dt in TARGETS:
        pts = sorted((r["wall_s"], r["rms_stress_error_pct"], r["h_mm"]) for r in done if r["target_dt_s"] == dt)
        if not pts:
            continue
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label="target dt %g s" % dt)
        for w, e, h in pts:
            ax.annotate("%g" % h, (w, e), textcoords="offset points", xytext=(4, 3), fontsize=7)
    # Pareto front: no other run is both faster and more accurate.
    front = sorted((r["wall_s"], r["rms_stress_error_pct"]) for r in done)
    pareto, best = [], float("inf")
    for w, e in front:
        if e < best:
            pareto.append((w, e))
            best = e
    ax.plot([p[0] for p in pareto], [p[1] for p in pareto], "k--", lw=1.5, label="Pareto front", zorder=0)
    ax.scatter([p[0] for p in pareto], [p[1] for p in pareto], s=120, facecolors="none", edgecolors="k")
    ax.axhline(5.0, color="r", lw=0.8, ls=":", label="5 % RMS criterion")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time to 21 s, s (one core)")
    ax.set_ylabel("RMS stress error over the solid, % of peak (worst of 5 s, 21 s)")
    ax.set_title("Weiner–Boley 2D: labels are cell sizes in mm")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
