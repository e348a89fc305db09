#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The billet benchmark: the full 17 s of cases/billet.toml on one core, timed, and the same run with
every value of its target_dt schedule halved; then compare_runs.py checks that the results do not move (shell
thickness within 2 %, stresses within 0.2 MPa).  Usage: halving_study.py [MENISCUS] [OUT_DIR] [key=value ...]
(defaults: build/meniscus, results/billet_halving). Takes about 1 + 2 minutes on a free core."""
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")


def run(exe, out, sets):
    cmd = [exe, "run", os.path.join(ROOT, "cases", "billet.toml"), "-o", out]
    for s in sets:
        cmd += ["--set", s]
    log = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    cpu = os.times().children_user
    return log, s, cpu


def main():
    exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "meniscus")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "results", "billet_halving")
    extra = sys.argv[3:]
    log, a, cpu_a = run(exe, os.path.join(out, "case"), extra)
    # The resolved deck of the run gives the schedule: target_dt = { t = [...], value = [...] }, a number or "auto".
    with open(os.path.join(out, "case", "deck.resolved.toml")) as f:
        resolved = f.read().splitlines()

    def key(name):
        return next(l for l in resolved if l.startswith(name + " ")).split("=", 1)[1].split("#")[0].strip()

    line = key("target_dt")
    m = re.search(r"\{\s*t\s*=\s*\[([^\]]*)\],\s*value\s*=\s*\[([^\]]*)\]", line)
    if m:
        ts = m.group(1).replace(" ", "")
        vs = ",".join(repr(0.5 * float(v)) for v in m.group(2).split(","))
        halved = [f"time.target_dt={{t=[{ts}],value=[{vs}]}}"]
    elif line.strip('"') == "auto":
        # The automatic step brings each audited ratio (∝ Δt²) to a fraction of its limit: a quarter of both
        # limits halves every step the goal sets.
        halved = [f"time.energy_ratio_warning={0.25 * float(key('energy_ratio_warning'))!r}",
                  f"time.added_mass_limit={0.25 * float(key('added_mass_limit'))!r}"]
    else:
        halved = [f"time.target_dt={0.5 * float(line)!r}"]
    _, b, cpu_b = run(exe, os.path.join(out, "halved"), extra + halved)
    for name, s, cpu in (("case", a, cpu_a), ("halved step", b, cpu_b - cpu_a)):
        print(f"{name}: {s['steps']} steps, {s['wall_s']:.1f} s wall, {cpu:.1f} s CPU, "
              f"{s['ns_per_element_step']:.0f} ns per element-step (wall), {1e9 * cpu / (s['steps'] * s['elements']):.0f} "
              f"(CPU), max KE/SE {s['max_kinetic_to_strain_energy_ratio']:.3g}, peak RSS {s['peak_rss_mb']:.0f} MB")
    return subprocess.run([sys.executable, os.path.join(HERE, "compare_runs.py"), os.path.join(out, "case"),
                           os.path.join(out, "halved")]).returncode


if __name__ == "__main__":
    sys.exit(main())
