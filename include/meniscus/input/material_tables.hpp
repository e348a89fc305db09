// SPDX-License-Identifier: MIT
// Property tables built from the scalar data a deck gives: enthalpy, liquid fraction, thermal strain.
//
// Enthalpy (the paper's H(T), eq. 1, latent heat included):
//     H(T) = ∫_0^T cp(θ) dθ + L · f_l(T),   f_l linear from 0 at the solidus to 1 at the liquidus,
// tabulated on [t_lo, t_hi] at every break point of cp, at 0 °C (so that H(0 °C) = 0), the solidus and the
// liquidus. There H is exact: cp is piecewise linear, so each segment integrates exactly by the trapezoid
// rule. Between break points where cp varies, ∫cp is quadratic; those segments are cut into `subdivisions`
// pieces, all nodes still exact. In particular H(liquidus) − H(solidus) = L + ∫cp over [solidus, liquidus].
//
// Thermal strain from a secant expansion coefficient, frozen above the solidus (the liquid carries no
// thermal stress):  ε_th(T) = α (min(T, solidus) − T_ref),  tabulated at t_lo and the solidus.
#pragma once
#include "meniscus/core/table.hpp"

namespace meniscus {

/// Requires t_lo < 0 ≤ ..., t_lo < solidus < liquidus < t_hi and cp > 0.
Table1D enthalpy_from_specific_heat(const Table1D& specific_heat, double latent_heat, double solidus,
                                    double liquidus, double t_lo, double t_hi, int subdivisions = 8);

/// 0 at (and below) the solidus, 1 at (and above) the liquidus, linear between.
Table1D linear_liquid_fraction(double solidus, double liquidus);

/// α (min(T, solidus) − reference); linear from t_lo (< solidus) up to the solidus, constant above.
Table1D thermal_strain_from_expansion(double expansion, double reference_temperature, double solidus, double t_lo);

}  // namespace meniscus
