#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""RSS over time and the audits of a long run (benchmarks/robustness/long_run.sh OUT_DIR): OUT_DIR/long_run.png and
a summary on stdout: RSS after set-up (first sample past 10 % of the run) against the last, per rank."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
rss = {}
with open(os.path.join(out, "rss.csv")) as f:
    for r in csv.DictReader(f):
        rss.setdefault(r["rank_pid"], []).append((float(r["elapsed_s"]), float(r["vmrss_kib"]) / 1024.0,
                                                  float(r["vmhwm_kib"]) / 1024.0, float(r["load1"])))
audit = []
with open(os.path.join(out, "audit.csv")) as f:
    for r in csv.DictReader(f):
        audit.append({k: float(v) for k, v in r.items()})

fig, ax = plt.subplots(1, 3, figsize=(15, 4))
for k, (pid, s) in enumerate(sorted(rss.items())):
    t = [x[0] / 60 for x in s]
    ax[0].plot(t, [x[1] for x in s], label=f"rank {k} RSS")
    ax[0].plot(t, [x[2] for x in s], ":", label=f"rank {k} peak")
    end = s[-1][0]
    settled = next(x for x in s if x[0] >= 0.1 * end)
    print(f"rank {k}: RSS {settled[1]:.1f} MiB at {settled[0]:.0f} s, {s[-1][1]:.1f} MiB at {s[-1][0]:.0f} s "
          f"(change {s[-1][1] - settled[1]:+.2f} MiB), peak {s[-1][2]:.1f} MiB")
ax[0].set_xlabel("wall time (min)")
ax[0].set_ylabel("MiB")
ax[0].legend()
ax[0].set_title("resident set per rank")
if audit:
    t = [a["sim_time_s"] for a in audit]
    ax[1].semilogy(t, [max(a["ke_se"], 1e-30) for a in audit], label="KE/SE")
    ax[1].set_xlabel("simulated time (s)")
    ax[1].legend()
    ax[1].set_title("energy audit")
    ax[2].plot(t, [a["heat_balance"] for a in audit])
    ax[2].set_xlabel("simulated time (s)")
    ax[2].set_title("heat balance (stored − boundary) / heat")
    print(f"audit: {len(audit)} progress lines to t = {t[-1]:.4g} s; max KE/SE {max(a['ke_se'] for a in audit):.3g}, "
          f"max |heat balance| {max(abs(a['heat_balance']) for a in audit):.2g}")
load = [x[3] for s in rss.values() for x in s]
print(f"load average (1 min) during the run: min {min(load):.2f}, mean {sum(load) / len(load):.2f}, max {max(load):.2f}")
fig.tight_layout()
fig.savefig(os.path.join(out, "long_run.png"), dpi=100)
