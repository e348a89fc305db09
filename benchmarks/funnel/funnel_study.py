#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The funnel studies of docs/funnel.md, run one at a time (nice) into OUT_DIR/<name>, skipping runs already done:

  funnel_study.py run MENISCUS OUT_DIR NAME [NAME ...]     # names from RUNS below, or 'all'
  funnel_study.py list

Each run records its CPU time (user, from the kernel's accounting of the child) and the load average before and
after in OUT_DIR/<name>/cpu.json; the 3D run goes through `mpirun -n 2`. The step schedule of a mesh is the
default's scaled by its cell size at the mold (the scaled-mass ratio (Δt/h)² and so the inertia stay those of the
default, whose halved step is checked)."""
import json
import os
import resource
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
CASE_2D = os.path.join(ROOT, "cases", "funnel_2d.toml")
CASE_HEX = os.path.join(ROOT, "cases", "funnel_2d_hex.toml")
CASE_3D = os.path.join(ROOT, "cases", "funnel_3d.toml")

# The default step schedule of cases/funnel_2d.toml (s) and the default mesh (m).
SCHEDULE_T = [0.0, 1.0, 2.0]
SCHEDULE_DT = [5.0e-5, 5.0e-5, 1.0e-4]
DEFAULT_MESH = (0.5e-3, 2.0e-3, 1.0e-3)  # h_mold, h_liquid, h_t
PAPER_MESH = (0.3e-3, 1.5e-3, 0.53e-3)   # 29 279 cells (the paper's 29 169)
REFINED_MESH = (0.15e-3, 0.8e-3, 0.27e-3)  # 109 780 cells (the paper's 109 224)
SECTION_3D = (0.5e-3, 2.0e-3, 3.0e-3)    # the 3D run's section (its 2D twin, and the sensitivities' mesh)


def mesh(h):
    return [f"mesh.parameters.h_mold={h[0]!r}", f"mesh.parameters.h_liquid={h[1]!r}", f"mesh.parameters.h_t={h[2]!r}"]


def schedule(r):
    return ["time.target_dt={t=[%s],value=[%s]}" % (",".join(repr(t) for t in SCHEDULE_T),
                                                   ",".join(repr(r * v) for v in SCHEDULE_DT))]


def scaled(h):
    """Mesh h with its step schedule scaled by its cell size at the mold."""
    return mesh(h) + schedule(h[0] / DEFAULT_MESH[0])


def funnel(key, value, mesh_key=None):
    """A funnel parameter changed in both the mold and the mesh drawn for it."""
    s = [f"contact[0].funnel.{key}={value!r}"]
    if mesh_key:
        s.append(f"mesh.parameters.{mesh_key}={value!r}")
    return s


# name: (deck, overrides, ranks)
RUNS = {
    "default": (CASE_2D, scaled(DEFAULT_MESH), 1),
    "halved": (CASE_2D, mesh(DEFAULT_MESH) + schedule(0.5), 1),
    "paper": (CASE_2D, scaled(PAPER_MESH), 1),
    "refined": (CASE_2D, scaled(REFINED_MESH), 1),
    "hex": (CASE_HEX, scaled(DEFAULT_MESH), 1),
    "section3d_2d": (CASE_2D, scaled(SECTION_3D), 1),
    "3d": (CASE_3D, scaled(SECTION_3D), 2),
    "C0_15": (CASE_2D, scaled(SECTION_3D) + funnel("crown", 0.015, "C0"), 1),
    "C0_35": (CASE_2D, scaled(SECTION_3D) + funnel("crown", 0.035, "C0"), 1),
    "Lf_700": (CASE_2D, scaled(SECTION_3D) + funnel("funnel_length", 0.7, "Lf"), 1),
    "Lf_1000": (CASE_2D, scaled(SECTION_3D) + funnel("funnel_length", 1.0, "Lf"), 1),
    "taper_0.6": (CASE_2D, scaled(SECTION_3D) + funnel("taper", 0.006, "taper"), 1),
    "taper_1.4": (CASE_2D, scaled(SECTION_3D) + funnel("taper", 0.014, "taper"), 1),
    "h0_1200": (CASE_2D, scaled(SECTION_3D) + ["contact[0].h0=1200.0"], 1),
    "h0_2500": (CASE_2D, scaled(SECTION_3D) + ["contact[0].h0=2500.0"], 1),
}


def run(exe, out_dir, name):
    deck, sets, ranks = RUNS[name]
    out = os.path.join(out_dir, name)
    if os.path.exists(os.path.join(out, "summary.json")):
        print(f"{name}: done already", flush=True)
        return
    cmd = ["nice", exe, "run", deck, "-q", "-o", out]
    if ranks > 1:
        env_root = ["env", "OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"]
        cmd = env_root + ["nice", "mpirun", "--oversubscribe", "-n", str(ranks), exe, "run", deck, "-q", "-o", out]
    for s in sets:
        cmd += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    load = open("/proc/loadavg").read().split()[:3]
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    info = {"cpu_user_s": after.ru_utime - before.ru_utime, "cpu_sys_s": after.ru_stime - before.ru_stime,
            "loadavg_before": load, "loadavg_after": open("/proc/loadavg").read().split()[:3], "ranks": ranks,
            "returncode": r.returncode, "overrides": sets}
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "cpu.json"), "w") as f:
        json.dump(info, f, indent=1)
    if r.returncode != 0:
        print(f"{name}: FAILED ({r.returncode}): {r.stderr[-2000:]}", flush=True)
        return
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    print(f"{name}: {s['steps']} steps, {s['elements']} cells, {info['cpu_user_s']:.0f} s CPU "
          f"({1e9 * info['cpu_user_s'] / (s['steps'] * s['elements']):.0f} ns per element-step), {s['wall_s']:.0f} s wall, "
          f"max KE/SE {s['max_kinetic_to_strain_energy_ratio']:.3g}, load {' '.join(load)}", flush=True)


def main():
    if len(sys.argv) < 2 or sys.argv[1] == "list":
        for k, (deck, sets, ranks) in RUNS.items():
            print(k, os.path.basename(deck), ranks, " ".join(sets))
        return
    exe, out_dir, names = sys.argv[2], sys.argv[3], sys.argv[4:]
    if names == ["all"]:
        names = list(RUNS)
    for name in names:
        run(exe, out_dir, name)


if __name__ == "__main__":
    main()
