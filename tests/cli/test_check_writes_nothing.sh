#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `meniscus check cases/weiner_boley_2d.toml` validates deck and mesh, exits 0 and writes nothing: not in the
# working folder, not next to the deck or the .geo it meshes. The mesh it reports is the one the .geo defines:
# nx = L/h = 0.03/1e-4 = 300 square cells in one row, 2 (nx + 1) = 602 nodes.
source "$(dirname "$0")/cli_lib.sh" "$@"

touch "$WORK/.before"
sleep 1  # file times have a one-second resolution on some file systems
"$MENISCUS" check "$SRC/cases/weiner_boley_2d.toml" >check.out 2>check.err
expect_rc 0 $? "check cases/weiner_boley_2d.toml"
expect_in check.out "weiner_boley_2d.toml is valid (602 nodes, 300 cells)" "check cases/weiner_boley_2d.toml"
[[ ! -s check.err ]] || fail "check wrote to stderr: $(cat check.err)"
written=$(find "$WORK" "$SRC/cases" "$SRC/meshes" -newer "$WORK/.before" ! -name check.out ! -name check.err \
  ! -path "$WORK")
[[ -z $written ]] || fail "check wrote files: $written"
[[ ! -e results ]] || fail "check created results/"
finish
