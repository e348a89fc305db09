#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Every #include "meniscus/<area>/..." in include/meniscus/<area>/ and src/<area>/ must point to the area itself
or to an area below it in this table, so that the layers never point upward: the kernels (thermal, mechanics,
contact) work on the model and know nothing of the deck, the solver or MPI; the deck (input) gathers the areas'
configs; the solver sits on top. Usage: check_layers.py SOURCE_DIR (exit 1 listing every violation)."""
import pathlib
import re
import sys

# area: the areas it may include (besides itself). Keep in the order of the layers (README "Layout").
ALLOWED = {
    "core": [],
    "mesh": ["core"],
    "parallel": ["core", "mesh"],
    "element": ["core", "mesh", "material"],
    "material": ["core"],
    "model": ["core", "mesh", "element", "material"],
    "thermal": ["core", "mesh", "element", "material", "model"],
    "mechanics": ["core", "mesh", "element", "material", "model"],
    "contact": ["core", "mesh", "element", "material", "model"],
    "implicit": ["core", "mesh", "element", "material", "model", "thermal", "mechanics", "contact"],
    "time": ["core"],
    "io": ["core", "mesh", "parallel"],
    "verification": ["core"],
    "input": ["core", "mesh", "element", "material", "model", "contact", "time", "io", "parallel"],
    "solver": ["core", "mesh", "parallel", "element", "material", "model", "thermal", "mechanics", "contact",
               "implicit", "time", "io", "input", "verification"],
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"meniscus/([a-z_]+)/')


def main(root: pathlib.Path) -> int:
    bad, areas_seen = [], set()
    for top in (root / "include" / "meniscus", root / "src"):
        for area_dir in sorted(p for p in top.iterdir() if p.is_dir()):
            area = area_dir.name
            areas_seen.add(area)
            if area not in ALLOWED:
                bad.append(f"{area_dir}: area '{area}' is not in the layer table of {__file__}")
                continue
            for f in sorted(area_dir.rglob("*")):
                if f.suffix not in (".hpp", ".cpp", ".h"):
                    continue
                for n, line in enumerate(f.read_text(encoding="utf-8").splitlines(), 1):
                    m = INCLUDE.match(line)
                    if m and m.group(1) != area and m.group(1) not in ALLOWED[area]:
                        bad.append(f"{f.relative_to(root)}:{n}: {area} may not include {m.group(1)}: {line.strip()}")
    for line in bad:
        print(line)
    if not bad:
        print(f"layers: {len(areas_seen)} areas, every include points down the table")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1])))
