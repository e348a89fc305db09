#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Do two billet runs agree? The step-halving criterion of docs/billet.md: shell thickness within 2 % and stresses within
0.2 MPa. Compares the solidus depth at the face centre and along the corner diagonal at every common output time
from 2 s on (earlier the shell is a few cells thick), and at the last common output the stresses the paper reports
(Figure 8: the surface compression and the sub-surface tensile island, i.e. the extremes of σx and σy) — the
criterion — and, for information, the cell-by-cell differences.
Usage: compare_runs.py RUN_A RUN_B   (both on the same mesh; e.g. the case and the case with target_dt halved)."""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from plot_billet import SOLIDUS, isotherm_depth, shell_lines  # noqa: E402


def load(run):
    h5 = h5py.File(os.path.join(run, "results.h5"), "r")
    steps = {round(float(g.attrs["time"]), 6): g for g in (h5["/steps"][n] for n in sorted(h5["/steps"]))}
    return h5["/mesh/coordinates"][:], steps


def main():
    (Xa, a), (Xb, b) = load(sys.argv[1]), load(sys.argv[2])
    if Xa.shape != Xb.shape or np.abs(Xa - Xb).max() > 1e-12:
        sys.exit("the runs are on different meshes")
    x, y = Xa[:, 0], Xa[:, 1]
    (face, rf), (diag, rd) = shell_lines(x, y)
    lines = (("face centre", face, rf), ("corner diagonal", diag, rd))
    times = sorted(t for t in set(a) & set(b) if t >= 2.0)
    if not times:
        sys.exit("no common output time from 2 s on")
    worst = 0.0
    for name, nodes, pos in lines:
        rel = []
        for t in times:
            sa = isotherm_depth(pos, a[t]["temperature"][:][nodes], SOLIDUS)
            sb = isotherm_depth(pos, b[t]["temperature"][:][nodes], SOLIDUS)
            rel.append(abs(sa - sb) / max(sa, 1e-12))
        k = int(np.argmax(rel))
        worst = max(worst, rel[k])
        print(f"{name} solidus depth: largest difference {100 * rel[k]:.2f} % (t = {times[k]:g} s)")
    t = times[-1]
    sa, sb = 1e-6 * a[t]["stress"][:, :2], 1e-6 * b[t]["stress"][:, :2]
    extremes = max(abs(sa.min() - sb.min()), abs(sa.max() - sb.max()))
    print(f"stress at t = {t:g} s: σ min {sa.min():.2f} vs {sb.min():.2f}, max {sa.max():.2f} vs {sb.max():.2f} MPa "
          f"(largest change {extremes:.3f} MPa)")
    d = np.abs(sa - sb).max(axis=1)
    print(f"  cell by cell: largest |Δσ| {d.max():.3f} MPa; {int((d > 0.2).sum())} of {len(d)} cells beyond 0.2 MPa")
    ok = worst <= 0.02 and extremes <= 0.2
    print("within 2 % / 0.2 MPa" if ok else "NOT within 2 % / 0.2 MPa")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
