#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Weiner–Boley FE error metrics (docs/verification.md, "FE verification"), the same definitions as the ctest
# tests/verification/test_weiner_boley_fe.cpp, for the benchmark scripts:
#   temperature  max |T_FE − T_ref| over nodes farther than one cell h from the front s(t)
#   stress       σy and σz at cell centroids against the reference at the same centroid (like with like):
#                surface (first cell), peak tension (max over cells, position by a parabola through the
#                maximum cell and its neighbours), zero crossing (linear between centroids), RMS over the cells
#                whose centroid lies in the solid (x_c < s), all relative to the reference's peak tension.
# The reference comes from `meniscus reference weiner-boley` sampled every 1 µm and interpolated linearly (its
# own interpolation error is below 1e-5 of the peak).
import csv
import os
import subprocess
import tempfile

import h5py
import numpy as np

_REF_CACHE = {}


def reference(meniscus, t, depth_mm=30.0):
    """(x_m, T_C, sigma_Pa) of the semi-analytical solution at time t, sampled every 1 µm."""
    key = (meniscus, t, depth_mm)
    if key not in _REF_CACHE:
        points = int(round(depth_mm * 1000)) + 1
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "ref.csv")
            subprocess.run([meniscus, "reference", "weiner-boley", "--time", repr(t), "--points", str(points),
                            "--depth", repr(depth_mm), "-o", f], check=True, stdout=subprocess.DEVNULL)
            a = np.genfromtxt(f, delimiter=",", skip_header=1)
        _REF_CACHE[key] = (a[:, 0] * 1e-3, a[:, 1], a[:, 2] * 1e6)
    return _REF_CACHE[key]


def front_position(t):
    """s(t) = 2 λ √(κ t) with Table I constants (λ, κ as in docs/verification.md)."""
    kappa = 33.0 / (7500.0 * 661.0)
    return 2.0 * 0.6651998076 * np.sqrt(kappa * t)


PEAK_TENSION = 11.2719e6  # Pa, reference (self-similar, all t)


def _peak(xc, s):
    i = int(np.argmax(s))
    if 0 < i < len(s) - 1:
        y0, y1, y2 = s[i - 1], s[i], s[i + 1]
        den = y0 - 2 * y1 + y2
        d = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        h = xc[i + 1] - xc[i]
        return y1 - 0.25 * (y0 - y2) * d, xc[i] + d * h
    return s[i], xc[i]


def _zero_crossing(xc, s):
    """First sign change from compression to tension, linearly interpolated between centroids."""
    for i in range(len(s) - 1):
        if s[i] < 0.0 <= s[i + 1]:
            return xc[i] + (xc[i + 1] - xc[i]) * (-s[i]) / (s[i + 1] - s[i])
    return float("nan")


def step_metrics(meniscus, h5file, step):
    """Metrics of one output step of a 2D (quad4) or one-layer 3D (hex8) Weiner–Boley run."""
    with h5py.File(h5file, "r") as f:
        xyz = f["/mesh/coordinates"][:]
        conn = f["/mesh/connectivity"][:]
        g = f["/steps/%06d" % step]
        t = float(g.attrs["time"])
        T = g["temperature"][:]
        sig = g["stress"][:]
    xr, Tr, sr = reference(meniscus, t)
    s_front = front_position(t)
    xc = xyz[conn, 0].mean(axis=1)
    order = np.argsort(xc)
    xc = xc[order]
    sig = sig[order]
    h = xc[1] - xc[0]
    # temperature at nodes away from the front
    xn = xyz[:, 0]
    away = np.abs(xn - s_front) > h * (1 + 1e-9)
    t_err = np.max(np.abs(T[away] - np.interp(xn[away], xr, Tr)))
    s_ref = np.interp(xc, xr, sr)
    solid = xc < s_front
    out = {"time": t, "h_mm": h * 1e3, "max_T_error_C": t_err}
    ref_peak, ref_xp = _peak(xc, s_ref)
    ref_x0 = _zero_crossing(xc, s_ref)
    for comp, col in (("y", 1), ("z", 2)):
        s = sig[:, col]
        pk, xp = _peak(xc, s)
        out[f"surface_{comp}_MPa"] = s[0] * 1e-6
        out[f"surface_{comp}_rel"] = abs(s[0] - s_ref[0]) / abs(s_ref[0])
        out[f"peak_{comp}_MPa"] = pk * 1e-6
        out[f"peak_{comp}_rel"] = abs(pk - ref_peak) / ref_peak
        out[f"peak_pos_{comp}_err_mm"] = abs(xp - ref_xp) * 1e3
        out[f"zero_pos_{comp}_err_mm"] = abs(_zero_crossing(xc, s) - ref_x0) * 1e3
        out[f"rms_{comp}_rel"] = np.sqrt(np.mean((s[solid] - s_ref[solid]) ** 2)) / PEAK_TENSION
    out["ref_surface_MPa"] = s_ref[0] * 1e-6
    out["ref_peak_MPa"] = ref_peak * 1e-6
    out["rms_rel"] = max(out["rms_y_rel"], out["rms_z_rel"])
    out["stress_y"] = sig[:, 1]
    out["xc"] = xc
    return out


def passes(m):
    """The verification criteria of docs/verification.md for one step."""
    ok = m["max_T_error_C"] <= 1.0
    for c in "yz":
        ok &= m[f"surface_{c}_rel"] <= 0.03 and m[f"peak_{c}_rel"] <= 0.03
        ok &= m[f"peak_pos_{c}_err_mm"] <= 0.2 and m[f"zero_pos_{c}_err_mm"] <= 0.2
        ok &= m[f"rms_{c}_rel"] <= 0.05
    return bool(ok)


def run_case(meniscus, deck, outdir, overrides):
    """Runs the CLI; returns the parsed summary.json."""
    import json
    cmd = [meniscus, "run", deck, "-q", "-o", outdir]
    for o in overrides:
        cmd += ["--set", o]
    r = subprocess.run(cmd, capture_output=True, text=True)
    summary = os.path.join(outdir, "summary.json")
    if r.returncode != 0 and not os.path.exists(summary):
        return {"status": "failed: " + (r.stderr.strip().splitlines() or ["?"])[-1]}
    with open(summary) as f:
        return json.load(f)


def write_csv(path, rows, columns):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([("%.6g" % r[c]) if isinstance(r[c], float) else r[c] for c in columns])


if __name__ == "__main__":
    import sys
    men, h5 = sys.argv[1], sys.argv[2]
    with h5py.File(h5, "r") as f:
        n = len(f["/steps"])
    for k in range(1, n):  # step 0 is the state at t = 0
        m = step_metrics(men, h5, k)
        print({a: (round(b, 5) if isinstance(b, float) else b) for a, b in m.items()
               if not isinstance(b, np.ndarray)}, "PASS" if passes(m) else "FAIL")
