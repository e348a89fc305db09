#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Numerical failure: exit 3 with a message that names the limit and the cell, and the last good state kept.
#  1. time.fixed_dt = 1e-3 s, some 4000 times the mechanical limit of a 1 mm Weiner–Boley cell (of order h / c:
#     c ≈ 2.7 km/s, the dilatational wave speed for E = 40 GPa, ν = 0.3, ρ = 7500 kg/m³, so h / c ≈ 3.7e-7 s):
#     refused with "mechanical stability limit" and the cell that sets it.
#  2. A run that fails mid-way: Young's modulus rising on cooling (80 GPa at 1000 °C, 40 GPa at the solidus),
#     so the limit shrinks as the chilled cell cools, and fixed_dt = 2e-7 s, just under the limit of the first
#     steps. The run must fail well after the start, and results.h5 must end with the last good state: finite,
#     at most 100 steps (the snapshot interval) before the failure, at the time the message reports, with
#     summary.json "failed: …".
#  3. The implicit method on a case with no solution: a solid J2 slab (σ_Y = 20 MPa) pushed by a pressure ramp
#     40 MPa/s past its limit load (uniaxial, σ_x = −p, yields at p = σ_Y: 0.5 s). Newton cannot converge past
#     it at any step; the step is cut back to time.min_dt and the run stops with exit 3, the step, the time and
#     the residual history, and results.h5 and summary.json hold the last good state (the step before).
source "$(dirname "$0")/cli_lib.sh" "$@"

"$MENISCUS" run "$SRC/cases/weiner_boley_2d.toml" -q --set time.end=1 --set "output.times=[]" \
  --set "mesh.parameters.h=1e-3" --set time.target_dt=0 --set time.fixed_dt=1e-3 -o far >far.out 2>far.err
expect_rc 3 $? "run with fixed_dt = 1e-3 s"
expect_in far.err "meniscus: numerical failure: fixed_dt = 0.001 s exceeds the mechanical stability limit" "fixed_dt = 1e-3 s"
grep -qE "set by cell [0-9]+ of block 'slab'" far.err || fail "fixed_dt = 1e-3 s: no cell named in: $(cat far.err)"

dt=2e-7
cat >stiffening.toml <<TOML
# Weiner–Boley slab, 1 mm cells, with a modulus that doubles as the solid cools and 10x the conductivity
# (so that the chilled cell cools within a few 0.01 s).
[mesh]
file = "$SRC/meshes/weiner_boley_2d.geo"
parameters = { h = 1.0e-3, L = 0.03 }

[material.stiffening]
model = "elastic_plastic"
density = 7500.0
conductivity = 330.0
specific_heat = 661.0
latent_heat = 272.0e3
solidus = 1494.35
liquidus = 1494.45
youngs_modulus = { T = [1000.0, 1494.35, 1494.45], value = [80.0e9, 40.0e9, 14.0e9] }
poisson_ratio = 0.3
expansion = 2.0e-5
reference_temperature = 1494.4
yield_stress = { T = [1000.0, 1494.35], value = [20.0e6, 0.03e6] }

[[block]]
group = "slab"
material = "stiffening"
integration = "reduced"
plane = "generalized_plane_strain"

[initial]
temperature = 1495.0

[[thermal_bc]]
group = "chill"
type = "temperature"
value = 1000.0

[[mechanical_bc]]
group = "bottom"
type = "fixed"
components = ["y"]

[[mechanical_bc]]
group = "top"
type = "tie"
components = ["y"]

[[mechanical_bc]]
group = "liquid_side"
type = "fixed"
components = ["x"]

[time]
end = 0.5
fixed_dt = $dt
TOML
"$MENISCUS" run stiffening.toml -q -o mid >mid.out 2>mid.err
expect_rc 3 $? "run stiffening.toml"
expect_in mid.err "exceeds the mechanical stability limit" "stiffening.toml"
grep -qE "set by cell [0-9]+ of block 'slab'" mid.err || fail "stiffening.toml: no cell named in: $(cat mid.err)"
t_fail=$(sed -n "s/.* of block 'slab' at t = \([0-9.e+-]*\) s;.*/\1/p" mid.err)
t_good=$(sed -n 's/.*wrote the last good state (t = \([0-9.e+-]*\) s).*/\1/p' mid.err)
[[ -n $t_fail && -n $t_good ]] || fail "stiffening.toml: failure or last-good time not reported: $(cat mid.err)"
t_fail=${t_fail:-0} t_good=${t_good:--1}
is_true "$t_fail > 1000 * $dt" || fail "stiffening.toml failed at t = $t_fail s, not mid-way"
is_true "$t_good > 0 && $t_good <= $t_fail && $t_fail - $t_good <= 101 * $dt" ||
  fail "last good state t = $t_good s is not within 100 steps before the failure at $t_fail s"
last=$("$H5_STEPS" last mid/results.h5) || fail "the last step of mid/results.h5 is not readable and finite"
t_last=${last#* }
is_true "($t_last - $t_good)^2 <= (1e-8 * $t_good)^2" || fail "results.h5 ends at t = $t_last s, message says $t_good s"
status=$(json_value mid/summary.json status)
[[ $status == "failed: "*"mechanical stability limit"* ]] || fail "mid/summary.json status: '$status'"

cat >limit_load.toml <<TOML
# A solid J2 slab (1 mm cells) pushed past its limit load by a pressure ramp: no equilibrium beyond 0.5 s.
[mesh]
file = "$SRC/meshes/weiner_boley_2d.geo"
parameters = { h = 1.0e-3, L = 0.01 }

[material.j2]
model = "elastic_plastic"
density = 7500.0
conductivity = 33.0
specific_heat = 661.0
latent_heat = 272.0e3
solidus = 1494.35
liquidus = 1494.45
youngs_modulus = 40.0e9
poisson_ratio = 0.3
expansion = 2.0e-5
yield_stress = 20.0e6

[[block]]
group = "slab"
material = "j2"

[initial]
temperature = 1000.0

[[mechanical_bc]]
group = "chill"
type = "fixed"
components = ["x"]

[[mechanical_bc]]
group = "bottom"
type = "fixed"
components = ["y"]

[[mechanical_bc]]
group = "top"
type = "tie"
components = ["y"]

[[mechanical_bc]]
group = "liquid_side"
type = "pressure"
value = { t = [0.0, 1.0], value = [0.0, 40.0e6] }

[time]
end = 1.0
method = "implicit"
initial_dt = 0.01
max_dt = 0.05
min_dt = 1.0e-5
TOML
"$MENISCUS" run limit_load.toml -q -o limit >limit.out 2>limit.err
expect_rc 3 $? "run limit_load.toml (implicit)"
expect_in limit.err "did not converge at dt = " "limit_load.toml"
expect_in limit.err "time.min_dt = 1e-05 s" "limit_load.toml"
expect_in limit.err "the mechanics" "limit_load.toml"
grep -qE "‖r‖∞ \(N\): [0-9.e+-]+(, [0-9.e+-]+)+" limit.err || fail "limit_load.toml: no residual history in: $(cat limit.err)"
grep -qE "implicit step [0-9]+ from t = " limit.err || fail "limit_load.toml: no step and time in: $(cat limit.err)"
t_fail=$(sed -n "s/.*implicit step [0-9]* from t = \([0-9.e+-]*\) s.*/\1/p" limit.err)
t_good=$(sed -n 's/.*wrote the last good state (t = \([0-9.e+-]*\) s).*/\1/p' limit.err)
[[ -n $t_fail && -n $t_good ]] || fail "limit_load.toml: failure or last-good time not reported: $(cat limit.err)"
t_fail=${t_fail:-0} t_good=${t_good:--1}
# The limit load is reached at 0.5 s: the last converged step ends just before it.
is_true "$t_fail > 0.45 && $t_fail <= 0.5" || fail "limit_load.toml stopped at t = $t_fail s, not at the limit load (0.5 s)"
is_true "($t_good - $t_fail)^2 <= (1e-9 * $t_fail)^2" || fail "last good state t = $t_good s, the failed step starts at $t_fail s"
last=$("$H5_STEPS" last limit/results.h5) || fail "the last step of limit/results.h5 is not readable and finite"
t_last=${last#* }
is_true "($t_last - $t_good)^2 <= (1e-8 * $t_good)^2" || fail "limit/results.h5 ends at t = $t_last s, message says $t_good s"
status=$(json_value limit/summary.json status)
[[ $status == "failed: implicit step "* ]] || fail "limit/summary.json status: '$status'"
finish
