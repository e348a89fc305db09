#!/usr/bin/env bash
# rank_invariance.sh MENISCUS COMPARE WORKDIR DECK [--set k=v ...]
# Runs DECK on 1, 2, 3 and 4 ranks and requires every field of every output step to have the 1-rank run's bits
# (nodal sums in global cell order, exact global sums: docs/parallel.md); then a checkpoint written on 3 ranks
# half-way is restarted on 2 and must agree as well. RANK_TOL sets a relative tolerance instead, per field if
# needed (compare_results syntax: "1e-12,stress=1e-6").
set -euo pipefail
meniscus=$1 compare=$2 work=$3 deck=$4
shift 4
tol=${RANK_TOL:-0}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work" && mkdir -p "$work"
for n in 1 2 3 4; do
  mpirun --oversubscribe -n $n "$meniscus" run "$deck" -q -o "$work/np$n" "$@" > "$work/np$n.log" 2>&1 ||
    { cat "$work/np$n.log"; exit 1; }
  [ $n -eq 1 ] || "$compare" "$work/np1/results.h5" "$work/np$n/results.h5" "$tol"
done
# N → M restart: stop on 3 ranks at half the end time, continue on 2.
end=$(grep -o '"end_time": [0-9.e+-]*' "$work/np1/summary.json" | awk '{print $2}')
half=$(awk -v e="$end" 'BEGIN{print e/2}')
mpirun --oversubscribe -n 3 "$meniscus" run "$deck" -q -o "$work/first" --stop-time "$half" "$@" > "$work/first.log" 2>&1 ||
  { cat "$work/first.log"; exit 1; }
mpirun --oversubscribe -n 2 "$meniscus" run "$deck" -q -o "$work/second" --restart "$work/first" "$@" > "$work/second.log" 2>&1 ||
  { cat "$work/second.log"; exit 1; }
# The restarted run writes the outputs after the restart time: compare its last step with the 1-rank run's.
"$compare" "$work/np1/results.h5" "$work/second/results.h5" "$tol" last
# RANK_CONTINUE=1: the same restart in the first run's own folder continues its results.h5, whose every step
# (before and after the restart) must then have the 1-rank run's bits.
if [ "${RANK_CONTINUE:-0}" = 1 ]; then
  cp -r "$work/first" "$work/continued"
  mpirun --oversubscribe -n 2 "$meniscus" run "$deck" -q -o "$work/continued" --restart "$work/continued" "$@" \
    > "$work/continued.log" 2>&1 || { cat "$work/continued.log"; exit 1; }
  "$compare" "$work/np1/results.h5" "$work/continued/results.h5" "$tol"
  echo "a 3 -> 2 rank restart continued in its own folder has every step of the 1-rank run"
fi
echo "rank invariance: 1, 2, 3, 4 ranks and a 3 -> 2 rank restart agree (tolerance $tol)"
