#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A full disk: the output folder on a small tmpfs (mount needs root; elsewhere the test reports itself skipped, exit
# 77: RLIMIT_FSIZE, the unprivileged stand-in, also caps Open MPI's own shared-memory files, and MPI_Init fails
# before the run writes anything). For sizes that run out inside a step file, the index,
# the XDMF or a checkpoint, the run must stop with exit 4 and a message naming the file and the reason, leave no
# temporary file, keep results.h5 readable (a prefix of the uninterrupted run, bit for bit), and leave a
# checkpoint.bin (when one was written) that restarts to the uninterrupted run's end bit for bit: never a partial
# checkpoint in place of a good one. Then the same on two ranks, which must end within the timeout (no hang).
# Usage: test_disk_full.sh MENISCUS H5_STEPS SOURCE_DIR WORK_DIR COMPARE KILL_SO
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/cli_lib.sh" "$@"
COMPARE=$5 SHIM=$6
source "$here/fault_lib.sh"

fault_reference REF
usage=$(du -sk REF | cut -f1)  # KiB, the whole output of the uninterrupted run
mkdir -p probe_mount
if ! mount -t tmpfs -o size=64k tmpfs probe_mount 2>/dev/null; then
  echo "SKIPPED: cannot mount a tmpfs here (needs root)"
  exit 77
fi
umount probe_mount
reason="No space left on device|0 B free on the file system"
echo "the uninterrupted run writes $usage KiB"

# run_full DIR KIB [mpirun -n N]: the run with KIB KiB of room in DIR; prints its exit code.
run_full() {
  local dir=$1 kib=$2
  shift 2
  mkdir -p "$dir"
  mount -t tmpfs -o "size=${kib}k" tmpfs "$dir" || { echo mount-failed; return; }
  timeout -k 5 120 "$@" "$MENISCUS" run "$FAULT_DECK" -q "${FAULT_ARGS[@]}" -o "$dir/out" >"$dir.log" 2>&1
  echo $?
}

check_full() {  # check_full DIR RC WHAT
  local dir=$1 rc=$2 what=$3
  expect_rc 4 "$rc" "$what"
  grep -qE "meniscus: output error( on rank [0-9]+)?: cannot write" "$dir.log" ||
    fail "$what: no 'output error: cannot write' message in $dir.log: $(cat "$dir.log")"
  grep -qE -- "$reason" "$dir.log" || fail "$what: no reason ($reason) in $dir.log: $(cat "$dir.log")"
  local left
  left=$(find "$dir/out" -name '*.tmp' 2>/dev/null)
  [[ -z $left ]] || fail "$what: temporary files left behind: $left"
  rm -rf "$dir.copy" && cp -r "$dir/out" "$dir.copy"  # checked and restarted off the full file system
  umount "$dir"
  fault_check_killed "$dir.copy" "$what"
}

# Fractions of the whole output: the first step files, the first checkpoint, later steps, the last checkpoint.
for pct in 20 40 60 80 95; do
  kib=$(((usage * pct) / 100))
  rc=$(run_full "F$pct" "$kib")
  check_full "F$pct" "$rc" "$pct % of the room ($kib KiB)"
done
for pct in 20 40; do  # one inside a collective step-file write, one in rank 0's checkpoint
  kib=$(((usage * pct) / 100))
  rc=$(run_full "P$pct" "$kib" mpirun --oversubscribe -n 2)
  [[ $rc != 124 ]] || fail "two ranks, $kib KiB: still running after 120 s (a hang)"
  check_full "P$pct" "$rc" "two ranks, $pct % of the room ($kib KiB)"
done
finish
