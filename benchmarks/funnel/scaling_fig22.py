#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The explicit half of the paper's Figure 22: single-core CPU time for 0.1 s of the funnel 2D slice against the
number of DOF, on meshes from about 20k to 500k DOF, at one fixed target step (mass scaling reaches it on every
mesh, so the step count is the same and the cost per element-step is what the slope measures).

  scaling_fig22.py MENISCUS OUT_DIR [DOCS_DIR]

Runs one mesh at a time (nice), CPU time = the child's user time; writes funnel_scaling.csv and
funnel_scaling.png (normalised by the smallest mesh, as the paper) with the fitted slope of log CPU against
log DOF. The paper: 1.41 (explicit), 1.92 (implicit), normalised by 23 s at 20k DOF."""
import json
import math
import os
import resource
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
# h_mold, h_liquid, h_t (m): the default mesh scaled by a factor.
FACTORS = [1.3, 0.9, 0.62, 0.42, 0.3, 0.25]
BASE = (0.5e-3, 2.0e-3, 1.0e-3)
TARGET_DT = 5.0e-5


def main():
    exe, out = sys.argv[1], sys.argv[2]
    docs = sys.argv[3] if len(sys.argv) > 3 else os.path.join(ROOT, "docs")
    rows = []
    for f in FACTORS:
        h = [f * v for v in BASE]
        d = os.path.join(out, f"scale_{f:g}")
        if not os.path.exists(os.path.join(d, "summary.json")):
            cmd = ["nice", exe, "run", os.path.join(ROOT, "cases", "funnel_2d.toml"), "-q", "-o", d,
                   "--set", f"mesh.parameters.h_mold={h[0]!r}", "--set", f"mesh.parameters.h_liquid={h[1]!r}",
                   "--set", f"mesh.parameters.h_t={h[2]!r}", "--set", "time.end=0.1", "--set", "output.times=[]",
                   "--set", "output.interval=0", "--set", "output.fields=[\"temperature\"]",
                   "--set", f"time.target_dt={TARGET_DT!r}"]
            load = open("/proc/loadavg").read().split()[:3]
            before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            cpu = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before
            with open(os.path.join(d, "cpu.json"), "w") as fh:
                json.dump({"cpu_user_s": cpu, "loadavg_before": load,
                           "loadavg_after": open("/proc/loadavg").read().split()[:3]}, fh)
        with open(os.path.join(d, "summary.json")) as fh:
            s = json.load(fh)
        with open(os.path.join(d, "cpu.json")) as fh:
            c = json.load(fh)
        rows.append((s["dofs"], s["elements"], s["steps"], c["cpu_user_s"], s["wall_s"], c["loadavg_before"]))
        print(f"factor {f:g}: {s['dofs']} DOF, {s['elements']} cells, {s['steps']} steps, {c['cpu_user_s']:.1f} s CPU "
              f"({1e9 * c['cpu_user_s'] / (s['steps'] * s['elements']):.0f} ns per element-step), load "
              f"{' '.join(c['loadavg_before'])}", flush=True)
    rows.sort()
    lx = [math.log(r[0]) for r in rows]
    ly = [math.log(r[3]) for r in rows]
    n = len(rows)
    mx, my = sum(lx) / n, sum(ly) / n
    slope = sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
    print(f"fitted slope of log CPU against log DOF: {slope:.3f} (paper: explicit 1.41, implicit 1.92)")
    with open(os.path.join(docs, "funnel_scaling.csv"), "w") as fh:
        fh.write("dofs,cells,steps,cpu_user_s,wall_s,ns_per_element_step_cpu\n")
        for r in rows:
            fh.write(f"{r[0]},{r[1]},{r[2]},{r[3]:.2f},{r[4]:.2f},{1e9 * r[3] / (r[2] * r[1]):.1f}\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    d0, c0 = rows[0][0], rows[0][3]
    ax.loglog([r[0] for r in rows], [r[3] / c0 for r in rows], "o-", label=f"Meniscus, slope {slope:.2f}")
    xs = [rows[0][0], rows[-1][0]]
    for p, style in ((1.41, "--"), (1.92, ":"), (1.0, "-.")):
        ax.loglog(xs, [(x / d0) ** p for x in xs], style, color="gray", label=f"DOF^{p:g}" +
                  (" (paper, explicit)" if p == 1.41 else " (paper, implicit)" if p == 1.92 else " (linear)"))
    ax.set_xlabel("DOF")
    ax.set_ylabel(f"CPU time for 0.1 s / CPU at {d0} DOF ({c0:.1f} s)")
    ax.set_title(f"funnel 2D, fixed target step {TARGET_DT * 1e6:g} µs (Fig. 22, explicit)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "funnel_scaling.png"), dpi=80)
    plt.close(fig)


if __name__ == "__main__":
    main()
