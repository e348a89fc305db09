#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A checkpoint that does not belong to the run is refused before anything is written (exit 2), naming the mismatch:
#   - another deck: the model keys that differ, with both values of the first (checkpoint_identity.hpp);
#   - another mesh (here the same .geo at another length): both mesh hashes and their sizes;
#   - a damaged file: one flipped byte, or truncated: the checksum;
# while the keys a continuation may change ([time], [output], [parallel]) are accepted, and the continued run
# equals the uninterrupted longer run bit for bit.
# Usage: test_checkpoint_mismatch.sh MENISCUS H5_STEPS SOURCE_DIR WORK_DIR COMPARE [KILL_SO]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/cli_lib.sh" "$@"
COMPARE=$5
source "$here/fault_lib.sh"

"$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" --stop-time 0.2 -o A >A.out 2>&1
expect_rc 0 $? "run A (--stop-time 0.2)"
[[ -s A/checkpoint.bin ]] || fail "run A wrote no checkpoint"

refused() {  # refused WHAT OUT_DIR TEXT [run args]
  local what=$1 dir=$2 text=$3
  shift 3
  "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" "$@" -o "$dir" >"$dir.out" 2>"$dir.err"
  expect_rc 2 $? "$what"
  expect_in "$dir.err" "$text" "$what"
  [[ -e $dir ]] && fail "$what: wrote $dir/"
}
refused "another deck" D1 "material.table1.density: checkpoint 7500, now 7000" --restart A \
  --set material.table1.density=7000
expect_in D1.err "A/checkpoint.bin: does not match this run: the deck differs in 1 key" "another deck"
refused "two keys differ" D2 "the deck differs in 2 keys: material.table1.conductivity, material.table1.density" \
  --restart A --set material.table1.density=7000 --set material.table1.conductivity=30
refused "another mesh" D3 "the mesh differs: the checkpoint's has 602 nodes and 300 cells (hash " --restart A \
  --set mesh.parameters.L=0.02
expect_in D3.err "this run's 402 nodes and 200 cells (hash " "another mesh"

mkdir -p FLIP TRUNC
size=$(stat -c %s A/checkpoint.bin)
cp A/checkpoint.bin FLIP/checkpoint.bin
printf '\x5a' | dd of=FLIP/checkpoint.bin bs=1 seek=$((size / 2)) conv=notrunc status=none
refused "one flipped byte" D4 "FLIP/checkpoint.bin: damaged checkpoint (its checksum does not match" --restart FLIP
head -c $((size - 100)) A/checkpoint.bin >TRUNC/checkpoint.bin
refused "a truncated file" D5 "TRUNC/checkpoint.bin: damaged checkpoint" --restart TRUNC

# Run control may change: a checkpoint of a run to 0.4 s continues to 0.5 s and equals the uninterrupted 0.5 s
# run bit for bit. (Both keep one output schedule: every output time is landed on exactly, so the schedule shapes
# the step sequence — 3 × 0.05 and 0.15 are different doubles.)
sched=(--set "output.times=[0.05, 0.1, 0.15, 0.2]" --set output.interval=0.1)
"$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" "${sched[@]}" --stop-time 0.2 -o S >S.out 2>&1
expect_rc 0 $? "run S (to 0.4 s, stopped at 0.2 s)"
"$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" "${sched[@]}" --set time.end=0.5 -o L >L.out 2>&1
expect_rc 0 $? "the uninterrupted 0.5 s run"
"$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" "${sched[@]}" --set time.end=0.5 --restart S -o C >C.out 2>&1
expect_rc 0 $? "restart of S with time.end = 0.5"
"$COMPARE" L/results.h5 C/results.h5 0 within >C.cmp 2>&1 || fail "the continued run differs: $(cat C.cmp)"
expect_in C.cmp "3 steps agree" "the continued run's outputs at 0.3, 0.4, 0.5 s"
finish
