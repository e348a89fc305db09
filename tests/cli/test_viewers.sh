#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every viewer reads every field. A 2D run with every output field (a mold contact for the contact fields) and a
# 3D run, each with three outputs; then READER reads each results.xdmf and compares all it returns with the HDF5
# datasets, bit for bit (tests/io/read_with_*.py):
#   meshio    meshio's XDMF time-series reader (Debian python3-meshio), run by /usr/bin/python3
#   paraview  ParaView's Xdmf3ReaderS, Xdmf3ReaderT and legacy XDMFReader, run by pvpython
# Called as: bash test_viewers.sh MENISCUS H5_STEPS SOURCE_DIR WORK_DIR READER [PVPYTHON]
source "$(dirname "$0")/cli_lib.sh" "${@:1:4}"
reader=$5
all_fields='["temperature", "displacement", "velocity", "stress", "von_mises_stress", "principal_stress",
  "equivalent_plastic_strain", "liquid_fraction", "active_law", "mass_scaling", "gap", "contact_pressure",
  "heat_flux", "gap_conductance", "mold_normal"]'
sed "s#\.\./meshes/#$SRC/meshes/#" "$SRC/cases/weiner_boley_2d.toml" >wb_mold.toml
cat >>wb_mold.toml <<'TOML'

[[contact]]
group = "liquid_side"
mold = [[0.0301, -0.01], [0.0301, 0.01]]
TOML
"$MENISCUS" run wb_mold.toml -q --set time.end=0.02 --set output.interval=0.01 --set "output.fields=$all_fields" \
  -o two_d >two_d.out 2>two_d.err
expect_rc 0 $? "2D run with every field"
"$MENISCUS" run "$SRC/cases/weiner_boley_3d.toml" -q --set time.end=0.02 --set output.interval=0.01 \
  --set "mesh.parameters.L=0.003" --set "output.probe[0].end=[0.003, 0.0, 0.0]" --set "output.probe[0].points=31" \
  -o three_d >three_d.out 2>three_d.err
expect_rc 0 $? "3D run"
for dir in two_d three_d; do
  case $reader in
    meshio) /usr/bin/python3 "$SRC/tests/io/read_with_meshio.py" "$dir" >"$dir.$reader.log" 2>&1 ;;
    paraview) "$6" "$SRC/tests/io/read_with_paraview.py" "$dir" >"$dir.$reader.log" 2>&1 ;;
    *) fail "unknown reader '$reader'" ;;
  esac
  rc=$?
  [[ $rc == 0 ]] || fail "$reader on $dir/results.xdmf: $(grep -E 'FAIL|Error' "$dir.$reader.log" | head -5)"
  grep -c "steps compared\|read by meshio" "$dir.$reader.log" >/dev/null || fail "$reader read nothing of $dir"
done
finish
