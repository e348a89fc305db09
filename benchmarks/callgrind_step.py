#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Instructions per element-step of the explicit step, counted by valgrind (independent of the machine's load).

Usage: callgrind_step.py STEP_DRIVER CASE N [STEPS] [--top K]
Runs `valgrind --tool=callgrind --collect-atstart=no STEP_DRIVER CASE N` for STEPS timed steps (default 5; only
those are collected, see step_driver.cpp) and prints the total Ir per element-step and, per function, its own
(exclusive) Ir per element-step and share. Compare two builds with the same arguments: the ratio of the totals is
the change in work, which CPU time under load cannot show reliably. It does not see latency or memory stalls."""
import collections
import os
import re
import subprocess
import sys
import tempfile


def parse(path):
    names, own = {}, collections.Counter()
    fn, after_calls = None, False

    def name(tok):
        m = re.match(r"\((\d+)\)(?: (.*))?", tok)
        if not m:
            return tok
        if m.group(2):
            names[m.group(1)] = m.group(2)
        return names.get(m.group(1), m.group(1))

    for line in open(path, errors="replace"):
        if line.startswith("fn="):
            fn = name(line[3:].strip())
        elif line.startswith("cfn="):
            name(line[4:].strip())
        elif line.startswith("calls="):
            after_calls = True  # the next cost line is the call's inclusive cost
        elif line[:1].isdigit() or line[:1] in "+-*":
            parts = line.split()
            if len(parts) >= 2:
                if after_calls:
                    after_calls = False
                else:
                    own[fn] += int(parts[1])
    return own


def main():
    args = [a for a in sys.argv[1:]]
    top = 12
    if "--top" in args:
        i = args.index("--top")
        top = int(args[i + 1])
        del args[i:i + 2]
    if len(args) < 3:
        sys.exit(__doc__)
    exe, case, n = args[0], args[1], int(args[2])
    steps = int(args[3]) if len(args) > 3 else 5
    cells = n ** (2 if case.replace("steel_", "").startswith("quad4") else 3)
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "callgrind.out")
        run = subprocess.run(["valgrind", "--tool=callgrind", "--collect-atstart=no", f"--callgrind-out-file={out}",
                              exe, case, str(n), str(steps * cells)], capture_output=True, text=True, check=True)
        line = [l for l in run.stdout.splitlines() if l.startswith("step_driver/")][0]
        steps = int(re.search(r"steps=(\d+)", line).group(1))
        own = parse(out)
    total = sum(own.values())
    per = 1.0 / (steps * cells)
    print(f"{case} N={n}: {cells} cells, {steps} steps: {total * per:.1f} Ir per element-step")
    for f, v in own.most_common(top):
        print(f"  {v * per:9.1f} {100.0 * v / total:5.1f} %  {f[:100]}")


if __name__ == "__main__":
    main()
