#!/usr/bin/env python3
"""Speed-up and parallel efficiency from strong_scaling.sh's CSV."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
cases = sorted({r["case"] for r in rows}, key=lambda c: [r["case"] for r in rows].index(c))
fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
for c in cases:
    rs = [r for r in rows if r["case"] == c]
    n = [int(r["ranks"]) for r in rs]
    a.plot(n, [float(r["speedup"]) for r in rs], "o-", label=f"{c} ({rs[0]['dofs']} DOF)")
    b.plot(n, [float(r["efficiency"]) for r in rs], "o-", label=c)
top = max(int(r["ranks"]) for r in rows)
a.plot([1, top], [1, top], "k--", lw=0.8, label="ideal")
a.set_xlabel("ranks"), a.set_ylabel("speed-up"), a.legend(fontsize=8), a.grid(alpha=0.3)
b.axhline(0.9, color="g", ls=":", lw=0.8), b.axhline(0.8, color="r", ls=":", lw=0.8)
b.set_xlabel("ranks"), b.set_ylabel("parallel efficiency"), b.set_ylim(0, 1.2), b.grid(alpha=0.3)
fig.suptitle("Meniscus strong scaling (explicit coupled step)")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
