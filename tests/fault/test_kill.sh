#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# kill -9 during a run, a few trials (benchmarks/robustness/kill_study.sh runs hundreds). Each trial kills the
# Weiner–Boley run (0.4 s, an output every 0.05 s, a checkpoint every 0.1 s) either at its k-th write system call
# into the output folder (the kill_at_write.so injector: a step file, the index, a checkpoint; on two ranks a rank
# inside a collective HDF5 write; half of them torn, with half of that write's bytes on disk) or at a random
# moment. Then:
#   - results.h5, when it exists, opens and every step it lists has the uninterrupted run's bits (compare_results
#     within), and it lists at least the steps results.xdmf lists (the index is renamed before the XDMF);
#   - checkpoint.bin, when it exists, restarts (--restart) to the end with the uninterrupted run's bits at every
#     output after the checkpoint, and its last output equals the uninterrupted run's last.
# Usage: test_kill.sh MENISCUS H5_STEPS SOURCE_DIR WORK_DIR COMPARE KILL_SO [TRIALS]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/cli_lib.sh" "$@"
COMPARE=$5 SHIM=$6 TRIALS=${7:-6}
source "$here/fault_lib.sh"

fault_reference REF
total=$(fault_count_writes CNT)
((total > 20)) || fail "only $total writes counted in the output folder"
echo "the run makes $total writes into its output folder"
for ((i = 1; i <= TRIALS; ++i)); do
  k=$(((i * total) / (TRIALS + 1)))
  fault_kill_at_write "K$i" "$k" $((i % 2))
  fault_check_killed "K$i" "kill at write $k of $total (torn $((i % 2)))"
done
# At random moments of the second half of the run (the first is start-up and meshing).
for i in 1 2; do
  t=$(awk -v w="$FAULT_WALL" -v s="$RANDOM" 'BEGIN { srand(s); printf "%.3f", w * (0.5 + 0.5 * rand()) }')
  fault_kill_after "T$i" "$t"
  fault_check_killed "T$i" "kill after $t s of $FAULT_WALL s"
done
# Two ranks: the step files go through collective MPI-IO writes, and a rank dies inside one of them.
FAULT_LAUNCH=(mpirun --oversubscribe -n 2)
total2=$(fault_count_writes CNT2)
echo "on two ranks the busiest rank makes $total2 writes into the output folder"
for i in 1 2; do
  k=$(((i * total2) / 3))
  fault_kill_at_write "M$i" "$k" $((i % 2))
  fault_check_killed "M$i" "two ranks, kill at write $k of $total2 (torn $((i % 2)))"
done
finish
