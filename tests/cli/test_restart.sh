#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Restart is bit-for-bit. The Weiner–Boley case to 0.4 s with outputs every 0.1 s, three ways:
#   A: straight through;  B: --stop-time 0.2 (writes B/checkpoint.bin);  C: --restart B, to the same end.
# The step sequence of C continues that of A exactly (the stop falls on a step boundary), so A and C must agree
# bit for bit at every output after the restart, and take the same number of steps. C's results.h5 holds the
# outputs after the restart time only (its own numbering from 000000), B's those up to the stop.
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
[[ $(times_of A) == "0.1 0.2 0.3 0.4" ]] || fail "A/results.h5 output times: '$(times_of A)', expected 0.1 0.2 0.3 0.4"
[[ $(times_of B) == "0.1 0.2" ]] || fail "B/results.h5 output times: '$(times_of B)', expected 0.1 0.2"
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
# A checkpoint of another format version is refused with exit 2, saying so, and nothing is written.
mkdir -p OLD && { printf 'MNSCKPT3'; head -c 64 B/checkpoint.bin | tail -c 56; } > OLD/checkpoint.bin
"$MENISCUS" run "$deck" -q "${set_args[@]}" --restart OLD -o D >D.out 2>D.err
expect_rc 2 $? "run D (--restart from an old-format checkpoint)"
grep -q "checkpoint format 3 of another Meniscus version" D.err || fail "run D's message: $(cat D.err)"
[[ ! -e D ]] || fail "run D wrote D/"
finish
