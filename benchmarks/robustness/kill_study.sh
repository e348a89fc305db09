#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# kill -9 study (docs/robustness.md): the Weiner–Boley run of the fault tests (0.4 s, an output every 0.05 s, a
# checkpoint every 0.1 s), on one rank and on two, killed
#   - at EVERY write call it makes into its output folder (kill_at_write.so), whole and torn (half the bytes) — on
#     two ranks the rank that makes that write dies, inside a collective HDF5 write for the step files — and
#   - at RANDOM_TRIALS random moments of its wall time (on two ranks both ranks die),
# each trial checked like tests/fault/test_kill.sh: results.h5 opens and holds a bit-exact prefix of the
# uninterrupted one-rank run, and checkpoint.bin restarts (on as many ranks) to the end bit for bit.
#     bash benchmarks/robustness/kill_study.sh [OUT_DIR] [RANDOM_TRIALS]     (from the repository root, after a build)
# Writes OUT_DIR/kill_study.csv (one row per trial) and prints the totals. About 30 minutes on 2 cores.
# MENISCUS=path/to/an/older/meniscus runs the same study on another build (its own results layout).
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(realpath -m "${1:-benchmarks/robustness/results/kill}")
random_trials=${2:-40}
build=${BUILD:-$root/build}
meniscus=$(realpath "${MENISCUS:-$build/meniscus}")
# cli_lib.sh cleans and enters OUT_DIR; fault_lib.sh has the case and the checks.
source "$root/tests/cli/cli_lib.sh" "$meniscus" "$build/tests/cli/h5_steps" "$root" "$out"
COMPARE=$build/tests/mpi/compare_results SHIM=$build/tests/fault/kill_at_write.so
source "$root/tests/fault/fault_lib.sh"

fault_reference REF
csv=kill_study.csv
echo "ranks,kind,at,torn,readable_steps,xdmf_steps,checkpoint,passed" >"$csv"
trial() {  # trial RANKS KIND AT TORN DIR: check DIR, append a row
  local before=$failures line steps xdmf ckpt
  line=$(fault_check_killed "$5" "$1 rank(s), $2 $3 torn=$4")
  steps=$(sed -n 's/.*: \([0-9]*\) steps readable.*/\1/p' <<<"$line")
  xdmf=$(sed -n 's/.*(XDMF lists \([0-9]*\)).*/\1/p' <<<"$line")
  [[ $line == *"no checkpoint yet"* ]] && ckpt=none || ckpt=yes
  echo "$1,$2,$3,$4,${steps:-0},${xdmf:-0},$ckpt,$([[ $failures == "$before" ]] && echo 1 || echo 0)" >>"$csv"
  rm -rf "$5" "$5.R"
}
for ranks in 1 2; do
  FAULT_LAUNCH=()
  ((ranks > 1)) && FAULT_LAUNCH=(mpirun --oversubscribe -n "$ranks")
  total=$(fault_count_writes "CNT$ranks")
  echo "$ranks rank(s): uninterrupted run $FAULT_WALL s wall (one rank), $total write calls into the output folder"
  for torn in 0 1; do
    for ((k = 1; k <= total; ++k)); do
      fault_kill_at_write "W$k" "$k" "$torn"
      trial "$ranks" write "$k" "$torn" "W$k"
    done
    echo "  write sweep (torn=$torn) done: $failures failures so far"
  done
  for ((i = 1; i <= random_trials; ++i)); do
    t=$(awk -v w="$FAULT_WALL" -v s="$RANDOM$i" 'BEGIN { srand(s); printf "%.3f", w * rand() }')
    fault_kill_after "T$i" "$t"
    trial "$ranks" time "$t" 0 "T$i"
  done
  echo "  $random_trials random kills done: $failures failures so far"
done
awk -F, 'NR > 1 { k = $1 " rank(s), " $2; n[k]++; ok[k] += $8; if ($7 == "yes") ck[k]++ }
         END { for (k in n) printf "%s kills: %d trials, %d passed, %d restarted from a checkpoint bit for bit\n",
                                    k, n[k], ok[k], ck[k] }' "$csv"
echo "rows in $out/$csv"
finish
