#!/usr/bin/env bash
# rebalance.sh MENISCUS COMPARE WORKDIR DECK [--set k=v ...]
# Repartitioning from the state keeps the bits: DECK on 1 rank, then on 3 ranks repartitioned every tenth of the
# end time with solid cells weighing 3, must have the same bits; and a restart of a 2-rank checkpoint on 3 ranks
# with the weights (repartitioned at once from the checkpoint's state) must too. The rebalances must also have
# happened (the progress lines say so).
set -euo pipefail
meniscus=$1 compare=$2 work=$3 deck=$4
shift 4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work" && mkdir -p "$work"
"$meniscus" run "$deck" -q -o "$work/np1" "$@" > "$work/np1.log" 2>&1 || { cat "$work/np1.log"; exit 1; }
end=$(grep -o '"end_time": [0-9.e+-]*' "$work/np1/summary.json" | awk '{print $2}')
every=$(awk -v e="$end" 'BEGIN{print e/10}')
mpirun --oversubscribe -n 3 "$meniscus" run "$deck" -o "$work/np3" "$@" --set parallel.solid_cell_weight=3 \
  --set parallel.rebalance_interval="$every" > "$work/np3.log" 2>&1 || { cat "$work/np3.log"; exit 1; }
count=$(grep -c "repartitioned" "$work/np3.log" || true)
[ "$count" -ge 5 ] || { echo "expected at least 5 repartitions, the log shows $count"; cat "$work/np3.log"; exit 1; }
"$compare" "$work/np1/results.h5" "$work/np3/results.h5" 0
half=$(awk -v e="$end" 'BEGIN{print e/2}')
mpirun --oversubscribe -n 2 "$meniscus" run "$deck" -q -o "$work/first" --stop-time "$half" "$@" > "$work/first.log" 2>&1 ||
  { cat "$work/first.log"; exit 1; }
mpirun --oversubscribe -n 3 "$meniscus" run "$deck" -o "$work/second" --restart "$work/first" "$@" \
  --set parallel.solid_cell_weight=3 > "$work/second.log" 2>&1 || { cat "$work/second.log"; exit 1; }
grep -q "repartitioned" "$work/second.log" || { echo "the restart did not repartition"; cat "$work/second.log"; exit 1; }
"$compare" "$work/np1/results.h5" "$work/second/results.h5" 0 last
[ ! -e "$work/np3/rebalance.bin" ] || { echo "rebalance.bin was left behind"; exit 1; }
echo "rebalance: $count repartitions on 3 ranks and a weighted 2 -> 3 restart keep the 1-rank run's bits"
