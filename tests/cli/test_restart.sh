#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Restart is bit-for-bit. The Weiner–Boley case to 0.4 s with outputs every 0.1 s, three ways:
#   A: straight through;  B: --stop-time 0.2 (writes B/checkpoint.bin);  C: --restart B, to the same end.
# The step sequence of C continues that of A exactly (the stop falls on a step boundary), so A and C must agree
# bit for bit at every output after the restart, and take the same number of steps. Every fresh run starts its
# results with the state at t = 0; C's results.h5 holds the outputs after the restart time only (its own
# numbering from 000000), B's those up to the stop.
source "$(dirname "$0")/cli_lib.sh" "$@"

deck=$SRC/cases/weiner_boley_2d.toml
set_args=(--set time.end=0.4 --set "output.times=[]" --set output.interval=0.1)
"$MENISCUS" run "$deck" -q "${set_args[@]}" -o A >A.out 2>A.err
expect_rc 0 $? "run A (to 0.4 s)"
"$MENISCUS" run "$deck" -q "${set_args[@]}" --stop-time 0.2 -o B >B.out 2>B.err
expect_rc 0 $? "run B (--stop-time 0.2)"
[[ -s B/checkpoint.bin ]] || fail "run B wrote no B/checkpoint.bin"
"$MENISCUS" run "$deck" -q "${set_args[@]}" --restart B -o C >C.out 2>C.err
expect_rc 0 $? "run C (--restart B)"

times_of() { "$H5_STEPS" times "$1/results.h5" | awk '{ printf "%s%.12g", (NR > 1 ? " " : ""), $2 }'; }
[[ $(times_of A) == "0 0.1 0.2 0.3 0.4" ]] || fail "A/results.h5 output times: '$(times_of A)', expected 0 0.1 0.2 0.3 0.4"
[[ $(times_of B) == "0 0.1 0.2" ]] || fail "B/results.h5 output times: '$(times_of B)', expected 0 0.1 0.2"
[[ $(times_of C) == "0.3 0.4" ]] || fail "C/results.h5 output times: '$(times_of C)', expected 0.3 0.4"

"$H5_STEPS" same-last A/results.h5 C/results.h5 || fail "the final steps of A and C differ"
"$H5_STEPS" same-at A/results.h5 C/results.h5 0.3 || fail "the t = 0.3 s outputs of A and C differ"
"$H5_STEPS" same-at A/results.h5 B/results.h5 0.2 || fail "the t = 0.2 s outputs of A and B differ"

for key in steps thermal_substeps end_time; do
  a=$(json_value A/summary.json "$key") c=$(json_value C/summary.json "$key")
  [[ -n $a && $a == "$c" ]] || fail "summary.json $key: A '$a', C '$c'"
done
[[ $(json_value C/summary.json status) == completed ]] || fail "C/summary.json status: $(json_value C/summary.json status)"
is_true "$(json_value B/summary.json end_time) >= 0.2" || fail "B stopped at $(json_value B/summary.json end_time) s"
# The line probe CSVs of C restart their numbering too (probes/times.csv maps number to time); each must be
# the same text (values written to 17 digits) as A's at the same time.
probe_at() {  # probe_at DIR TIME: the probe file of that output, empty if none
  local idx
  idx=$(awk -F, -v t="$2" 'NR > 1 && ($2 - t)^2 <= (1e-12 * t)^2 { print $1 }' "$1/probes/times.csv")
  [[ -n $idx ]] && printf '%s/probes/thickness_%06d.csv' "$1" "$idx"
}
for t in 0.3 0.4; do
  a=$(probe_at A $t) c=$(probe_at C $t)
  [[ -n $a && -n $c ]] || { fail "no probe output at t = $t s in A ('$a') or C ('$c')"; continue; }
  cmp -s "$a" "$c" || fail "probe at t = $t s: $a and $c differ"
done
# A restart in its own folder continues its results: B2 (a copy of B) restarted with -o B2 holds the whole history
# 0 … 0.4 s in one results.h5 (and one probe series), its later steps bit-identical to A's.
cp -r B B2
"$MENISCUS" run "$deck" -q "${set_args[@]}" --restart B2 -o B2 >B2.out 2>B2.err
expect_rc 0 $? "run B2 (--restart B2 -o B2: continue in the same folder)"
[[ $(times_of B2) == "0 0.1 0.2 0.3 0.4" ]] || fail "B2/results.h5 output times: '$(times_of B2)', expected 0 0.1 0.2 0.3 0.4"
"$H5_STEPS" same-last A/results.h5 B2/results.h5 || fail "the final steps of A and the continued B2 differ"
"$H5_STEPS" same-at A/results.h5 B2/results.h5 0.1 || fail "the t = 0.1 s outputs of A and B2 differ"
[[ $(tail -n +2 B2/probes/times.csv | cut -d, -f1 | tr '\n' ' ') == "0 1 2 3 4 " ]] ||
  fail "B2/probes/times.csv indices: $(tail -n +2 B2/probes/times.csv | cut -d, -f1 | tr '\n' ' ')"
cmp -s A/probes/thickness_fronts.csv B2/probes/thickness_fronts.csv ||
  fail "the shell-front series of A and of the continued B2 differ"
for i in 3 4; do
  cmp -s "$(printf 'A/probes/thickness_%06d.csv' $i)" "$(printf 'B2/probes/thickness_%06d.csv' $i)" ||
    fail "probe output $i of A and of the continued B2 differ"
done
grep -q "\"run_id\"" B2/summary.json || fail "B2/summary.json has no run_id"
[[ $(json_value B2/summary.json run_id) == "$(json_value B/summary.json run_id)" ]] ||
  fail "the continued run B2 has another run id than B"
# Steps written after the checkpoint are replaced, not kept: B3 holds A's results (to 0.4 s) but B's checkpoint
# (0.2 s); its continuation drops 0.3 and 0.4 and writes them again, identical to A's.
cp -r B B3 && cp A/results.h5 B3/results.h5
"$MENISCUS" run "$deck" -q "${set_args[@]}" --restart B3 -o B3 >B3.out 2>B3.err
expect_rc 0 $? "run B3 (continue over steps written after the checkpoint)"
[[ $(times_of B3) == "0 0.1 0.2 0.3 0.4" ]] || fail "B3/results.h5 output times: '$(times_of B3)'"
"$H5_STEPS" same-at A/results.h5 B3/results.h5 0.3 || fail "the t = 0.3 s outputs of A and B3 differ"

# The same for the implicit method: its step controller and Newton counters travel in the checkpoint, so the
# restarted run takes the uninterrupted run's steps with the same bits.
ideck=$SRC/cases/weiner_boley_2d_implicit.toml
"$MENISCUS" run "$ideck" -q "${set_args[@]}" -o IA >IA.out 2>IA.err
expect_rc 0 $? "implicit run IA (to 0.4 s)"
"$MENISCUS" run "$ideck" -q "${set_args[@]}" --stop-time 0.2 -o IB >IB.out 2>IB.err
expect_rc 0 $? "implicit run IB (--stop-time 0.2)"
"$MENISCUS" run "$ideck" -q "${set_args[@]}" --restart IB -o IC >IC.out 2>IC.err
expect_rc 0 $? "implicit run IC (--restart IB)"
"$H5_STEPS" same-last IA/results.h5 IC/results.h5 || fail "the final steps of implicit IA and IC differ"
"$H5_STEPS" same-at IA/results.h5 IC/results.h5 0.3 || fail "the t = 0.3 s outputs of implicit IA and IC differ"
for key in steps newton_iterations heat_iterations cutbacks end_time; do
  a=$(json_value IA/summary.json "$key") c=$(json_value IC/summary.json "$key")
  [[ -n $a && $a == "$c" ]] || fail "implicit summary.json $key: IA '$a', IC '$c'"
done

# --stop-time off the output times: the run stops at the first step boundary past it and ends its results with
# that state, the one its checkpoint holds.
"$MENISCUS" run "$deck" -q "${set_args[@]}" --stop-time 0.25 -o E >E.out 2>E.err
expect_rc 0 $? "run E (--stop-time 0.25)"
t_e=$(json_value E/summary.json end_time)
last_e=$("$H5_STEPS" last E/results.h5) || fail "E/results.h5 has no readable last step"
is_true "${last_e#* } == $t_e && $t_e >= 0.25 && $t_e < 0.2501" ||
  fail "E: last frame at ${last_e#* } s, summary end_time $t_e s, expected one frame at the stop (>= 0.25 s)"

# Refused restarts: exit 2, the reason and the key or what differs, and no output folder.
refused() {  # refused NAME "EXPECTED TEXT" ARGS...
  local name=$1 want=$2
  shift 2
  "$MENISCUS" run "$deck" -q "$@" -o "$name" >"$name.out" 2>"$name.err"
  expect_rc 2 $? "run $name"
  expect_in "$name.err" "$want" "run $name"
  [[ ! -e $name ]] || fail "run $name wrote $name/"
}
refused F "time.end: time.end = 0.1 s is not after the checkpoint time 0.2" \
  --set time.end=0.1 --set "output.times=[]" --set output.interval=0.1 --restart B
refused G "does not match this run: the deck differs in 1 key: material.table1.conductivity (material.table1.conductivity: checkpoint 33, now 40)" \
  "${set_args[@]}" --set material.table1.conductivity=40 --restart B
refused H "does not match this run: the mesh differs: the checkpoint's has 602 nodes and 300 cells" \
  "${set_args[@]}" --set mesh.parameters.h=2e-4 --restart B
# A folder reused by a run that wrote no checkpoint: its old checkpoint.bin is stale.
cp -r B S
"$MENISCUS" run "$deck" -q --set time.end=0.1 --set "output.times=[]" -o S >S.out 2>S.err
expect_rc 0 $? "run S (a fresh run into a copy of B)"
refused K "S/checkpoint.bin: is stale: it was written by run $(json_value B/summary.json run_id)" "${set_args[@]}" --restart S

# A checkpoint of another format version is refused with exit 2, saying so, and nothing is written.
mkdir -p OLD && { printf 'MNSCKPT3'; head -c 64 B/checkpoint.bin | tail -c 56; } > OLD/checkpoint.bin
"$MENISCUS" run "$deck" -q "${set_args[@]}" --restart OLD -o D >D.out 2>D.err
expect_rc 2 $? "run D (--restart from an old-format checkpoint)"
grep -q "checkpoint format 3 of another Meniscus version" D.err || fail "run D's message: $(cat D.err)"
[[ ! -e D ]] || fail "run D wrote D/"
finish
