#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A run that ends with its energy audit outside a limit: exit 5 (not 0), summary.json names the criterion, its
# peak and when it happened, and nothing says "completed". time.audit = "warn" downgrades it to a warning (exit
# 0). The case: the Weiner–Boley slice over 0.3 s with a 20 ms target step, 200 times the verified one: the scaled
# masses grow as the step squared, 4e4 times the verified case's added-mass ratio of about 2e6 at 0.3 s, far
# above the 1e9 limit, and the shell's inertia sets its stresses. The verified step (1e-4 s) passes.
source "$(dirname "$0")/cli_lib.sh" "$@"

wb=("$SRC/cases/weiner_boley_2d.toml" -q --set time.end=0.3 --set "output.times=[]")
"$MENISCUS" run "${wb[@]}" --set time.target_dt=0.02 -o coarse >coarse.out 2>coarse.err
expect_rc 5 $? "run with target_dt = 0.02 s"
expect_in coarse.err "meniscus: error: " "target_dt = 0.02 s"
expect_in coarse/summary.json '"status": "audit failed: ' "summary.json status"
expect_in coarse/summary.json '"within_limits": false' "summary.json audit"
grep -qE '"criterion": "(kinetic/strain energy ratio|added-mass ratio)"' coarse/summary.json ||
  fail "summary.json names no criterion: $(cat coarse/summary.json)"
grep -q "completed" coarse.out coarse/summary.json && fail "an audit failure says completed: $(cat coarse.out)"
# The peak is above its limit and happened within the run.
python3 - coarse/summary.json <<'PY' || fail "summary.json audit peak"
import json, sys
a = json.load(open(sys.argv[1]))["audit"]
c = a["kinetic_to_strain_energy_ratio"] if a["criterion"].startswith("kinetic") else a["added_mass_ratio"]
assert c["peak"] > c["limit"] and 0.0 < c["time"] <= 0.3 and c["step"] > 0, c
PY

"$MENISCUS" run "${wb[@]}" --set time.target_dt=0.02 --set time.audit=warn -o warned >warned.out 2>warned.err
expect_rc 0 $? "the same run with time.audit = warn"
expect_in warned.err "meniscus: warning: " "time.audit = warn"
expect_in warned/summary.json '"status": "completed outside the audit' "summary.json status with warn"

"$MENISCUS" run "${wb[@]}" -o verified >verified.out 2>verified.err
expect_rc 0 $? "the verified step"
expect_in verified/summary.json '"within_limits": true' "the verified step's audit"
finish
