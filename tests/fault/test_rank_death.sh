#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A rank that dies under mpirun (kill -9 of one of two ranks while they step) ends the whole job: mpirun exits
# non-zero within the timeout and no rank is left running — the other does not hang in its next collective call.
# Open MPI's runtime does this (a process that dies abnormally aborts the job); the test holds us to it.
# (mpirun's own exit status is then 137, "a rank was killed by signal 9"; 124 would be our timeout.)
# Usage: test_rank_death.sh MENISCUS H5_STEPS SOURCE_DIR WORK_DIR [COMPARE KILL_SO]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/cli_lib.sh" "$@"
source "$here/fault_lib.sh"

long=(--set time.end=21.0 --set time.target_dt=5e-5)  # minutes of stepping: it must not end by itself
timeout -k 5 90 mpirun --oversubscribe -n 2 "$MENISCUS" run "$FAULT_DECK" -q "${long[@]}" -o M >M.out 2>&1 &
job=$!
ranks=""
for _ in $(seq 300); do  # both ranks stepping: the output folder exists and mpirun has both children
  launcher=$(pgrep -P "$job" | head -1)  # timeout → mpirun → the two ranks
  ranks=$([[ -n $launcher ]] && pgrep -P "$launcher" | tr '\n' ' ')
  [[ -e M/results.h5 && $(wc -w <<<"$ranks") -ge 2 ]] && break
  sleep 0.1
done
[[ $(wc -w <<<"$ranks") -ge 2 ]] || fail "two ranks did not start: '$ranks'"
sleep 1
victim=$(awk '{print $NF}' <<<"$ranks")
t0=$(date +%s)
kill -KILL "$victim"
wait "$job"
rc=$?
t1=$(date +%s)
echo "mpirun exited $rc, $((t1 - t0)) s after rank pid $victim was killed"
[[ $rc != 0 ]] || fail "mpirun exited 0 after a rank was killed"
[[ $rc != 124 ]] || fail "mpirun still running 90 s after the start: the surviving rank hangs"
for p in $ranks; do  # mpirun may return while it still reaps the other rank: give it 10 s
  for _ in $(seq 100); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$p" 2>/dev/null && { fail "rank pid $p still running 10 s after the job ended"; kill -KILL "$p"; }
done
expect_in M.out "exited on signal 9" "mpirun's report of the killed rank"
finish
