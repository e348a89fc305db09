#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Seeds for the fuzz harnesses, from the repository's own decks, meshes and checkpoints:
#     bash tests/fuzz/make_seeds.sh OUT_DIR [MENISCUS]        (from the repository root, after a build)
# writes OUT_DIR/{deck,overrides,msh,checkpoint}/. The kept corpus (tests/fuzz/corpus/) is what fuzzing from these
# seeds found, minimised with -merge=1 (docs/robustness.md).
set -euo pipefail
out=$1
meniscus=${2:-./build/meniscus}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"/{deck,overrides,msh,checkpoint}

# Decks: every deck in the repository, its mesh path made relative to tests/input/good/ (where the harness puts it).
for f in tests/input/good/*.toml tests/input/bad/*.toml tests/input/mesh_bad/*.toml cases/*.toml tests/mpi/*.toml \
         benchmarks/scaling/*.toml; do
  sed -e "s|^file = \"\(\.\./\)*meshes/|file = \"../../../meshes/|" "$f" >"$out/deck/$(tr / _ <<<"$f")"
done

# Overrides: the --set lines of the bad decks, and one of every kind of key path.
grep -h '^# set: ' tests/input/bad/*.toml | sed 's/^# set: //' | awk '{ print > ("'"$out"'/overrides/bad_" NR) }'
i=0
while IFS= read -r line; do
  printf '%s' "$line" | tr '|' '\n' >"$out/overrides/kind_$i"
  i=$((i + 1))
done <<'LINES'
time.end=5
block[0].integration=full|block[0].plane=plane_strain
material.table1.density=7000|material.table1.conductivity={ T = [0.0, 1500.0], value = [30.0, 35.0] }
mesh.parameters.h=2e-4|mesh.scale=1.0
output.times=[1.0, 2.0]|output.fields=["temperature", "stress"]
thermal_bc[0].value=1100.0|mechanical_bc[1].components=["y"]
time.target_dt=[[0.0, 1e-4], [10.0, 2e-4]]
initial.temperature=1500.5|time.checkpoint_every=1.0|parallel.solid_cell_weight=3
LINES

# Meshes: the repository's .geo files meshed coarsely, as .msh 4.1 text, 2.2 text and 4.1 binary.
gmsh_seed() {  # name geo dim format [-setnumber k v ...]
  local name=$1 geo=$2 dim=$3 fmt=$4
  shift 4
  gmsh "meshes/$geo" -"$dim" -format "$fmt" "$@" -o "$out/msh/$name.msh" -v 0 >/dev/null
}
gmsh_seed square_41 unit_square.geo 2 msh41 -setnumber n 2
gmsh_seed square_22 unit_square.geo 2 msh22 -setnumber n 2
gmsh_seed cube_41 unit_cube.geo 3 msh41 -setnumber n 1
gmsh_seed wb2d_41 weiner_boley_2d.geo 2 msh41 -setnumber L 0.0005
gmsh_seed wb3d_41 weiner_boley_3d.geo 3 msh41 -setnumber L 0.0003
gmsh_seed square_bin unit_square.geo 2 msh41 -setnumber n 2 -bin

# Checkpoints: the fuzz_checkpoint case (tests/mpi/box_2d.toml at 4 × 4 cells) stopped at two moments.
case=(tests/mpi/box_2d.toml -q --set mesh.parameters.n=4)
tmp=$(mktemp -d)
"$meniscus" run "${case[@]}" --stop-time 0.002 -o "$tmp/a" >/dev/null
"$meniscus" run "${case[@]}" --stop-time 0.2 -o "$tmp/b" >/dev/null
cp "$tmp/a/checkpoint.bin" "$out/checkpoint/early.bin"
cp "$tmp/b/checkpoint.bin" "$out/checkpoint/later.bin"
rm -rf "$tmp"
for d in "$out"/*; do echo "$(basename "$d"): $(ls "$d" | wc -l) seeds, $(du -sk "$d" | cut -f1) KiB"; done
