// SPDX-License-Identifier: MIT
// Heat transfer across the shell–mold gap (Koric, Hibbeler & Thomas 2009, eq. 28; docs/billet.md):
//
//   h_g = h_0                              d ≤ d_0,      h_0 = h_g(d_0) (the value "corresponding to d_0")
//   h_g = 1 / (d / k_gas + R_c) + h_rad    d > d_0
//   h_rad = σ_SB (T_s² + T_m²)(T_s + T_m) / (1/ε_s + 1/ε_m − 1)   (temperatures in kelvin)
//
// k_gas is evaluated at the mean of the strand-surface and mold temperatures. Truncating at d_0 keeps the
// coefficient constant for gaps below the contact tolerance, so penalty chatter does not modulate the heat flow.
// Default gas: air at 1 atm (Incropera Table A.4), 300–1500 K.
#pragma once

#include "meniscus/core/table.hpp"

namespace meniscus {

struct GapConductance {
  double critical_gap = 1.0e-4;     ///< d_0, m
  Table1D gas_conductivity;         ///< W/(m K) vs °C
  double contact_resistance = 0.0;  ///< R_c, m² K/W
  double strand_emissivity = 0.8;
  double mold_emissivity = 0.5;

  /// h_g, W/(m² K), for a gap d (m, negative = penetration, treated as closed) and temperatures in °C.
  double operator()(double gap, double strand_temperature, double mold_temperature) const;
  /// ∂h_g/∂T_s at a fixed gap, W/(m² K²): the gas conductivity's slope (at the mean temperature, half of it) and
  /// the radiation term's (the implicit heat Jacobian).
  double strand_slope(double gap, double strand_temperature, double mold_temperature) const;
};

/// Air at 1 atm, W/(m K) vs °C: the Incropera Table A.4 points, 300–1500 K.
Table1D air_conductivity_table();

/// Effective radiation coefficient between two grey parallel plates, W/(m² K); temperatures in °C.
double radiation_coefficient(double strand_temperature, double mold_temperature, double strand_emissivity,
                             double mold_emissivity);

}  // namespace meniscus
