#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SIGINT ends a run cleanly at a step boundary: exit 130, summary.json with status "interrupted", a results.h5
# whose last step (the state at the interrupt) is readable and finite, and a checkpoint.bin that a restart
# accepts. The run (Weiner–Boley to 21 s with a 5e-5 s step: 420 000 steps, some 15 s of wall time alone) is
# interrupted about 1 s after its output file appears, i.e. after start-up and meshing, while it is stepping.
source "$(dirname "$0")/cli_lib.sh" "$@"

deck=$SRC/cases/weiner_boley_2d.toml
long=(--set time.target_dt=5e-5)
"$MENISCUS" run "$deck" -q "${long[@]}" -o S >S.out 2>S.err &
pid=$!
for _ in $(seq 300); do
  [[ -e S/results.h5 ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
[[ -e S/results.h5 ]] || fail "no S/results.h5 30 s after the start"
sleep 1
kill -INT "$pid"
wait "$pid"
expect_rc 130 $? "run interrupted by SIGINT"
status=$(json_value S/summary.json status)
[[ $status == interrupted ]] || fail "S/summary.json status '$status', expected 'interrupted'"
[[ -s S/checkpoint.bin ]] || fail "no S/checkpoint.bin"
last=$("$H5_STEPS" last S/results.h5) || fail "the last step of S/results.h5 is not readable and finite"
t_last=${last#* }
t_end=$(json_value S/summary.json end_time)
is_true "$t_last > 0 && $t_last < 21" || fail "last output at t = $t_last s, expected inside (0, 21)"
is_true "$t_last == $t_end" || fail "last output at t = $t_last s but summary.json end_time = $t_end s"
[[ -s S/results.xdmf ]] || fail "no S/results.xdmf"

# The checkpoint continues: a short restart from it (0.05 s more) completes.
t_stop=$(awk "BEGIN { printf \"%.9g\", $t_end + 0.05 }")
"$MENISCUS" run "$deck" -q "${long[@]}" --restart S --stop-time "$t_stop" -o R >R.out 2>R.err
expect_rc 0 $? "restart from the interrupted run's checkpoint to t = $t_stop s"
is_true "$(json_value R/summary.json end_time) >= $t_stop" || fail "restart stopped at $(json_value R/summary.json end_time) s"
finish
