// SPDX-License-Identifier: MIT
// Explicit heat conduction with an enthalpy method (paper eqs. 15–18).
//
//   C_a dH_a/dt = Q_a,   Q = −Σ_e k(T̄_e) G_e T_e + ∫_Γ N_a q dA,   G_e = ∫ ∇N·∇N dV,  C_a = Σ_e ρ ∫ N_a dV
//   H_a ← H_a + Δt Q_a / C_a,   T_a = T(H_a)
//
// Advancing the nodal enthalpy rather than the temperature conserves the latent heat exactly (Σ C ΔH equals
// the boundary heat to round-off, since the rows of G sum to zero) and lets a 0.1 °C mushy range pass without a
// tiny step: the apparent heat capacity there is large, which only raises the stable step. The step limit uses
// the sensible heat of eq. 19: Δt ≤ 2 ρ c_p / (k λ_max(G_e)/w_min), i.e. ρ c_p h²/(2k) for a square (eq. 18).
#pragma once

#include "meniscus/model/model.hpp"
#include "meniscus/model/nodal_sink.hpp"
#include "meniscus/model/stable_step.hpp"

namespace meniscus {

/// Fills model.heat with the conduction and surface heat flows at the current temperatures, time `t`, on one
/// rank: compute_surface_heat, then add_conduction of every cell straight into model.heat.
void compute_heat_flow(Model& model, double t);

/// Sets model.heat to the surface flows (flux, convection) at time `t` at the surface nodes this rank owns,
/// zero at the other nodes.
void compute_surface_heat(Model& model, double t);

/// Deposits the conduction flows of every block's cells in `subset` through `heat` (into model.heat) in cell
/// order.
void add_conduction(Model& model, const NodalSink& heat, CellSubset subset = CellSubset::all);

/// H += Δt Q/C, T = T(H), then prescribed temperatures at t_new. Returns the heat that entered through the
/// boundary in this step, J (surface flows plus the reactions of prescribed temperatures).
double advance_enthalpy(Model& model, double dt, double t_new);

/// Thermal stability limit at the current temperatures (no safety factor applied).
StableStep thermal_stable_step(const Model& model);

/// Σ C_a H_a, J: the stored enthalpy (for the heat balance).
double stored_enthalpy(const Model& model);

}  // namespace meniscus
