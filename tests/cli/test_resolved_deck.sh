#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The console and the resolved deck. A Weiner–Boley run with a mold 5 mm beyond its liquid side (a contact that
# never touches, and a far-mold warning) and `--set time.end=0.3` alone:
#   - stdout holds progress lines and the final two lines only (no deck echo); stderr the note on the dropped
#     output times and the warning, which summary.json records too;
#   - DIR/deck.resolved.toml holds every section, the [[contact]] included, and its mesh.file resolves from DIR;
#   - running that file, from another working folder, reproduces the run bit for bit (every output, every probe
#     file, the step count), and its own resolved deck is the same text.
# The same for 0.02 s of the billet deck, and its documented short run, `--set time.end=3`, passes `check` with the
# note.
source "$(dirname "$0")/cli_lib.sh" "$@"

sed "s#\.\./meshes/#$SRC/meshes/#" "$SRC/cases/weiner_boley_2d.toml" >wb_mold.toml
cat >>wb_mold.toml <<'TOML'

[[contact]]
group = "liquid_side"
mold = [[0.035, -0.01], [0.035, 0.01]]
TOML
"$MENISCUS" run wb_mold.toml --set time.end=0.3 --set output.interval=0.1 -o A >A.out 2>A.err
expect_rc 0 $? "run A"
bad_lines=$(grep -vE '^  t [0-9.e+-]+ +s \( *[0-9.]+%\)  step |^meniscus: completed at t = |^  results in ' A.out)
[[ -z $bad_lines ]] || fail "stdout holds more than progress lines: $(head -c 300 <<<"$bad_lines")"
expect_in A.err "meniscus: note: " "run A stderr"
expect_in A.err "output times after time.end = 0.3 s dropped: 5, 21 s" "run A stderr"
expect_in A.err "meniscus: warning: wb_mold.toml:71:8: contact[0].mold: the nearest node of 'liquid_side' is 5 mm" \
  "run A stderr"
expect_in A/summary.json "contact[0].mold: the nearest node of 'liquid_side' is 5 mm" "A/summary.json warnings"

resolved=A/deck.resolved.toml
[[ -s $resolved ]] || fail "no $resolved"
for section in "[mesh]" "[material.table1]" "[[block]]" "[initial]" "[[thermal_bc]]" "[[mechanical_bc]]" \
  "[[contact]]" "[time]" "[output]" "[[output.probe]]" "[parallel]"; do
  grep -qxF "$section" "$resolved" || fail "$resolved has no $section"
done
mesh_file=$(sed -n 's/^file = "\(.*\)"$/\1/p' "$resolved")
[[ $mesh_file != /* && -f A/$mesh_file ]] || fail "mesh.file '$mesh_file' of $resolved does not resolve from A/"

(cd / && "$MENISCUS" run "$WORK/$resolved" -q -o "$WORK/A2") >A2.out 2>A2.err
expect_rc 0 $? "run A/deck.resolved.toml from /"
times_of() { "$H5_STEPS" times "$1/results.h5" | awk '{ print $2 }'; }
[[ $(times_of A) == "$(times_of A2)" && -n $(times_of A) ]] || fail "output times: A '$(times_of A)', A2 '$(times_of A2)'"
for t in $(times_of A); do
  "$H5_STEPS" same-at A/results.h5 A2/results.h5 "$t" || fail "A and A2 differ at t = $t s"
done
for key in steps thermal_substeps end_time; do
  [[ $(json_value A/summary.json "$key") == "$(json_value A2/summary.json "$key")" ]] ||
    fail "summary.json $key: A $(json_value A/summary.json "$key"), A2 $(json_value A2/summary.json "$key")"
done
for f in A/probes/*.csv; do
  cmp -s "$f" "A2/probes/${f#A/probes/}" || fail "probe file $f differs in A2"
done
diff <(tail -n +2 A/deck.resolved.toml) <(tail -n +2 A2/deck.resolved.toml) >resolved.diff ||
  fail "the resolved deck of the rerun differs: $(head -c 400 resolved.diff)"

# The billet deck: a steel grade, a ferrostatic load (resolved as a pressure table), a tapered rounded-rectangle
# mold with h0, a skew mirror plane and two probes; 0.02 s of it, rerun from its resolved deck.
"$MENISCUS" run "$SRC/cases/billet.toml" -q --set time.end=0.02 --set output.interval=0.01 -o P >P.out 2>P.err
expect_rc 0 $? "run billet to 0.02 s"
(cd / && "$MENISCUS" run "$WORK/P/deck.resolved.toml" -q -o "$WORK/P2") >P2.out 2>P2.err
expect_rc 0 $? "run P/deck.resolved.toml"
[[ $(times_of P) == "$(times_of P2)" && -n $(times_of P) ]] || fail "billet output times: P '$(times_of P)', P2 '$(times_of P2)'"
for t in $(times_of P); do
  "$H5_STEPS" same-at P/results.h5 P2/results.h5 "$t" || fail "the billet and its resolved deck differ at t = $t s"
done
cmp -s P/probes/face_fronts.csv P2/probes/face_fronts.csv || fail "the billet's face fronts differ in P2"

# The 3D funnel piece on a coarse mesh: a funnel section, local time in the contact and in the ferrostatic load
# (resolved as a pressure with casting_speed and leading_edge), the mold-carried reference motion.
"$MENISCUS" run "$SRC/cases/funnel_3d.toml" -q --set mesh.parameters.h_t=0.01 --set mesh.parameters.h_mold=2e-3 \
  --set mesh.parameters.h_liquid=5e-3 --set mesh.parameters.nz=5 --set time.end=0.004 --set "output.times=[0.002,0.004]" \
  --set output.interval=0 -o F >F.out 2>F.err
expect_rc 0 $? "run the coarse funnel_3d to 0.004 s"
(cd / && "$MENISCUS" run "$WORK/F/deck.resolved.toml" -q -o "$WORK/F2") >F2.out 2>F2.err
expect_rc 0 $? "run F/deck.resolved.toml"
[[ $(times_of F) == "$(times_of F2)" && -n $(times_of F) ]] || fail "funnel output times: F '$(times_of F)', F2 '$(times_of F2)'"
for t in $(times_of F); do
  "$H5_STEPS" same-at F/results.h5 F2/results.h5 "$t" || fail "funnel_3d and its resolved deck differ at t = $t s"
done

"$MENISCUS" check "$SRC/cases/billet.toml" --set time.end=3 >billet.out 2>billet.err
expect_rc 0 $? "check cases/billet.toml --set time.end=3"
expect_in billet.err "output times after time.end = 3 s dropped: 5, 10, 17 s" "check billet --set time.end=3"
finish
