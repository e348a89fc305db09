#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Long run (docs/robustness.md): DECK (default benchmarks/robustness/long_run_3d.toml; cases/funnel_3d.toml is the
# 3D funnel piece) on RANKS ranks for WALL_S seconds of wall time, or to its end if sooner, then SIGINT (a clean stop
# with a checkpoint). NICE (default 0) lowers the ranks' priority on a shared machine: RSS does not depend on speed. Every SAMPLE_S seconds it records each rank's resident set
# (VmRSS, and VmHWM, the peak) from /proc and the load average; the progress lines give the energy audit (KE/SE,
# added mass) and the heat audit (stored enthalpy change against boundary heat) over the run.
#     bash benchmarks/robustness/long_run.sh [OUT_DIR] [WALL_S] [RANKS] [DECK]     (repository root, after a build)
# Writes OUT_DIR/rss.csv, OUT_DIR/audit.csv, OUT_DIR/run.log, OUT_DIR/out/ (results, summary.json) and, with
# plot_long_run.py, OUT_DIR/long_run.png. Defaults: 3600 s on 2 ranks.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(realpath -m "${1:-benchmarks/robustness/results/long_run}")
wall=${2:-3600}
ranks=${3:-2}
deck=$(realpath "${4:-$root/benchmarks/robustness/long_run_3d.toml}")
sample=${SAMPLE_S:-15}
meniscus=${MENISCUS:-$root/build/meniscus}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$out" && mkdir -p "$out"
cd "$out"
echo "start $(date -Is); $(uptime)" | tee load.txt
nice -n "${NICE:-0}" mpirun --oversubscribe -n "$ranks" "$meniscus" run "$deck" -o out >run.log 2>&1 &
job=$!
echo "elapsed_s,rank_pid,vmrss_kib,vmhwm_kib,load1" >rss.csv
t0=$(date +%s)
pids=""
while kill -0 "$job" 2>/dev/null; do
  now=$(($(date +%s) - t0))
  [[ -z $pids ]] && pids=$(pgrep -P "$job" | tr "\n" " " || true)
  load=$(cut -d' ' -f1 /proc/loadavg)
  for p in $pids; do
    [[ -r /proc/$p/status ]] || continue
    rss=$(awk '/^VmRSS/ { print $2 }' "/proc/$p/status" 2>/dev/null || true)
    hwm=$(awk '/^VmHWM/ { print $2 }' "/proc/$p/status" 2>/dev/null || true)
    [[ -n $rss ]] || continue
    echo "$now,$p,$rss,$hwm,$load" >>rss.csv
  done
  if ((now >= wall)); then
    echo "stopping at $now s: SIGINT to the ranks ($pids)"
    kill -INT $pids || true
    break
  fi
  sleep "$sample"
done
wait "$job" || echo "mpirun exited $?"
echo "end $(date -Is); $(uptime)" | tee -a load.txt
# The progress lines: t, step, KE/SE, added mass, heat balance (one per progress_interval of wall time).
echo "sim_time_s,step,ke_se,added_mass,heat_balance" >audit.csv
sed -n 's/^  t \([0-9.e+-]*\) *s.*step \([0-9]*\) .*KE\/SE \([0-9.e+-]*\)  added mass \([0-9.e+-]*\)  heat balance \([0-9.e+-]*\) .*/\1,\2,\3,\4,\5/p' \
  run.log >>audit.csv
/usr/bin/python3 "$root/benchmarks/robustness/plot_long_run.py" "$out" || true
cat out/summary.json
