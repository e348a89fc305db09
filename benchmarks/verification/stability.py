#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Stability study on cases/weiner_boley_2d.toml (0.1 mm; docs/verification.md, "Where the step fails"): sweep the
# target step of the mass scaling from the natural mechanical limit (fixed_dt just below it, no added mass) to
# 1e-2 s and record the KE/SE ratio, the added-mass ratio and the stress error against the reference at the end.
# The natural limit (2.1e-8 s with the deck's bulk viscosity) makes 21 s (1e9 steps) impossible, so:
#   series "long"  : target steps 1e-6 … 1e-2 s, to 2 s, deck as is (bulk viscosity 0.3) and with 0.06
#   series "short" : natural step, 1e-7 … 1e-4 s, to 0.05 s (front 0.77 mm), to show that mass scaling at small
#                    targets reproduces the unscaled run
# Writes docs/stability.csv and docs/stability.png.
#
#   /usr/bin/python3 benchmarks/verification/stability.py --meniscus build-wb/meniscus
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wb_metrics as wm  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
NATURAL_FIXED_DT = 2.0e-8  # just below 0.9 × the limit of the unscaled mesh (2.055e-8 s at bulk viscosity 0.3)
LONG = [1e-6, 1e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2]
SHORT = [0.0, 1e-7, 1e-6, 1e-5, 1e-4]
COLUMNS = ["series", "end_s", "bulk_viscosity", "target_dt_s", "fixed_dt_s", "status", "steps", "wall_s",
           "max_ke_se", "max_added_mass_ratio", "rms_stress_error_pct", "peak_error_pct", "surface_error_pct"]


def one(meniscus, series, end, bulk, target):
    row = {c: "" for c in COLUMNS}
    row.update(series=series, end_s=end, bulk_viscosity=bulk, target_dt_s=target,
               fixed_dt_s=NATURAL_FIXED_DT if target == 0.0 else 0.0)
    over = [f"time.end={end!r}", f"output.times=[{end!r}]", f"time.bulk_viscosity={bulk!r}",
            f"time.target_dt={target!r}", f"time.fixed_dt={row['fixed_dt_s']!r}"]
    deck = os.path.join(ROOT, "cases", "weiner_boley_2d.toml")
    with tempfile.TemporaryDirectory() as d:
        s = wm.run_case(meniscus, deck, d, over)
        row["status"] = s["status"]
        if s["status"] == "completed":
            m = wm.step_metrics(meniscus, os.path.join(d, "results.h5"), 1)  # step 0 is the state at t = 0
            row.update(steps=s["steps"], wall_s=s["wall_s"], max_ke_se=s["max_kinetic_to_strain_energy_ratio"],
                       max_added_mass_ratio=s["max_added_mass_ratio"], rms_stress_error_pct=100 * m["rms_rel"],
                       peak_error_pct=100 * max(m["peak_y_rel"], m["peak_z_rel"]),
                       surface_error_pct=100 * max(m["surface_y_rel"], m["surface_z_rel"]))
    print({k: row[k] for k in COLUMNS}, flush=True)
    return row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--meniscus", default=os.path.join(ROOT, "build-wb", "meniscus"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs"))
    a = ap.parse_args()
    rows = [one(a.meniscus, "long", 2.0, 0.3, dt) for dt in LONG]
    rows += [one(a.meniscus, "long", 2.0, 0.06, dt) for dt in LONG[1:]]
    rows += [one(a.meniscus, "short", 0.05, 0.3, dt) for dt in SHORT]
    wm.write_csv(os.path.join(a.out, "stability.csv"), rows, COLUMNS)
    plot(rows, os.path.join(a.out, "stability.png"))


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for bulk, mk in ((0.3, "o"), (0.06, "s")):
        r = [x for x in rows if x["series"] == "long" and x["bulk_viscosity"] == bulk and x["status"] == "completed"]
        dts = [x["target_dt_s"] for x in r]
        ax.plot(dts, [100 * x["max_ke_se"] for x in r], mk + "-", color="C0",
                label="max KE/SE, %% (bulk visc. %g)" % bulk)
        ax.plot(dts, [x["rms_stress_error_pct"] for x in r], mk + "-", color="C3",
                label="RMS stress error, %% of peak (bulk %g)" % bulk)
        ax.plot(dts, [x["peak_error_pct"] for x in r], mk + ":", color="C2",
                label="peak tension error, %% (bulk %g)" % bulk)
    ax.axhline(5.0, color="k", lw=0.8, ls="--", label="5 % (KE/SE rule; RMS criterion)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("target step with mass scaling, s (natural limit 2.1e-8 s)")
    ax.set_ylabel("%")
    ax.set_title("Weiner–Boley 2D, 0.1 mm, at t = 2 s")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    ax2 = ax.twinx()
    r = [x for x in rows if x["series"] == "long" and x["bulk_viscosity"] == 0.3 and x["status"] == "completed"]
    ax2.plot([x["target_dt_s"] for x in r], [max(x["max_added_mass_ratio"], 1e-3) for x in r], "^--",
             color="0.5", label="max added-mass ratio")
    ax2.set_yscale("log")
    ax2.set_ylabel("max added-mass ratio (grey)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
