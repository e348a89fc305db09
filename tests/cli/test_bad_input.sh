#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Bad input stops before anything is written. For every deck in tests/input/bad/ and tests/input/mesh_bad/ (the
# refusals that need the mesh: groups, planarity, a strand inside its mold), with its `# set:` overrides:
# `meniscus check` exits 2 and prints "<deck><expect>" on stderr, where `# expect:` gives the text after the
# file path (":LINE:COL: key: message" or ": --set k=v: key: message"), and `meniscus run DECK -o DIR` exits 2
# with the same message and leaves DIR non-existent. Then a gmsh mesh with one inverted quad: exit 2, the
# message names the deck line, the block and the gmsh element; the same mesh with that quad's node order
# reversed passes `check` (so the inverted cell, and nothing else, is what is refused).
source "$(dirname "$0")/cli_lib.sh" "$@"

# Prints "FAIL <deck>: reason" lines; run eight at a time (most of each call is MPI start-up, not CPU).
check_one() {
  local file=$1 name line expect="" rc
  local -a sets=()
  name=$(basename "$file" .toml)
  while IFS= read -r line && [[ $line == "#"* ]]; do
    [[ $line == "# expect: "* ]] && expect=${line#"# expect: "}
    [[ $line == "# set: "* ]] && sets+=(--set "${line#"# set: "}")
  done <"$file"
  [[ -n $expect ]] || { echo "FAIL $name: no '# expect:' line"; return; }
  local want="meniscus: error: $file$expect"
  "$MENISCUS" check "$file" "${sets[@]}" >"$name.check.out" 2>"$name.check.err"
  rc=$?
  [[ $rc == 2 ]] || echo "FAIL $name: check exited $rc, expected 2"
  grep -qF -- "$want" "$name.check.err" || echo "FAIL $name: check stderr lacks '$want'; got: $(cat "$name.check.err")"
  "$MENISCUS" run "$file" "${sets[@]}" -q -o "$name.results" >"$name.run.out" 2>"$name.run.err"
  rc=$?
  [[ $rc == 2 ]] || echo "FAIL $name: run exited $rc, expected 2"
  grep -qF -- "$want" "$name.run.err" || echo "FAIL $name: run stderr lacks '$want'; got: $(cat "$name.run.err")"
  [[ ! -e $name.results ]] || echo "FAIL $name: run created its output folder: $(ls -A "$name.results" | tr '\n' ' ')"
}
export -f check_one

decks=("$SRC"/tests/input/bad/*.toml "$SRC"/tests/input/mesh_bad/*.toml)
((${#decks[@]} >= 20)) || fail "only ${#decks[@]} decks in tests/input/bad"
printf '%s\0' "${decks[@]}" | xargs -0 -n1 -P8 bash -c 'check_one "$1"' _ >bad_decks.log 2>&1
while IFS= read -r line; do fail "${line#FAIL }"; done < <(grep '^FAIL ' bad_decks.log)
grep -v '^FAIL ' bad_decks.log >&2
echo "${#decks[@]} bad decks checked"

# --- An inverted cell. Two unit-mm quads; element 12 is listed clockwise (det J < 0) in bad.msh.
write_mesh() {  # write_mesh FILE "NODES OF ELEMENT 12"
  cat >"$1" <<MSH
\$MeshFormat
2.2 0 8
\$EndMeshFormat
\$PhysicalNames
2
1 1 "chill"
2 2 "slab"
\$EndPhysicalNames
\$Nodes
6
1 0 0 0
2 0.001 0 0
3 0.002 0 0
4 0 0.001 0
5 0.001 0.001 0
6 0.002 0.001 0
\$EndNodes
\$Elements
3
7 1 2 1 1 1 4
11 3 2 2 1 1 2 5 4
12 3 2 2 1 $2
\$EndElements
MSH
}
write_mesh bad.msh "2 5 6 3"
write_mesh good.msh "2 3 6 5"
for m in bad good; do
  cat >"$m.toml" <<TOML
# Two quad4 cells of Table I steel, chilled on the left.
[mesh]
file = "$m.msh"

[material.plate]
density = 7500.0
conductivity = 33.0
specific_heat = 661.0
latent_heat = 272.0e3
solidus = 1494.35
liquidus = 1494.45
youngs_modulus = { T = [1494.35, 1494.45], value = [40.0e9, 14.0e9] }
poisson_ratio = 0.3
expansion = 2.0e-5
yield_stress = { T = [1000.0, 1494.35], value = [20.0e6, 0.03e6] }

[[block]]
group = "slab"
material = "plate"

[initial]
temperature = 1495.0

[[thermal_bc]]
group = "chill"
type = "temperature"
value = 1000.0

[time]
end = 0.01
TOML
done
"$MENISCUS" check good.toml >good.check.out 2>good.check.err
expect_rc 0 $? "check good.toml (the control: bad.msh with element 12 counter-clockwise)"
expect_in good.check.out "(6 nodes, 2 cells)" "check good.toml"
"$MENISCUS" check bad.toml >bad.check.out 2>bad.check.err
expect_rc 2 $? "check bad.toml (inverted element 12)"
expect_in bad.check.err "meniscus: error: bad.toml:3:8: mesh.file: " "check bad.toml"
expect_in bad.check.err "inverted quad4 cell in block 'slab' (gmsh element 12," "check bad.toml"
"$MENISCUS" run bad.toml -q -o bad.results >bad.run.out 2>bad.run.err
expect_rc 2 $? "run bad.toml"
expect_in bad.run.err "(gmsh element 12," "run bad.toml"
[[ ! -e bad.results ]] || fail "run bad.toml created its output folder"
finish
