#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Times a short billet run through the CLI and prints the cost per element-step from its summary.json.

Usage: time_billet.py [MENISCUS] [END_S] [key=value ...]   (defaults: build/meniscus, 0.5 s)
The run is cases/billet.toml as written (mold contact, ferrostatic load, steel) stopped at END_S (--stop-time, so
the KE/SE audit keeps the deck's 17 s end and counts from 0.17 s), without field output; extra key=value pairs go to
--set (e.g. mesh.parameters.h_t=0.4e-3 for the paper-size mesh)."""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def main():
    exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "meniscus")
    end = sys.argv[2] if len(sys.argv) > 2 else "0.5"
    sets = ["output.times=[]", "output.interval=0"] + sys.argv[3:]
    with tempfile.TemporaryDirectory() as out:
        cmd = [exe, "run", os.path.join(ROOT, "cases", "billet.toml"), "-q", "-o", out, "--stop-time", end]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    print(f"billet to {end} s: {s['elements']} cells, {s['steps']} steps, {s['thermal_substeps']} thermal sub-steps, "
          f"{s['wall_s']:.2f} s wall, {s['ns_per_element_step']:.0f} ns per element-step, "
          f"max KE/SE {s['max_kinetic_to_strain_energy_ratio']:.3g}")


if __name__ == "__main__":
    main()
