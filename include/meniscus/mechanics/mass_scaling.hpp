// SPDX-License-Identifier: MIT
// Variable mass scaling (paper §2.2; OpenRadioss `dtnodams`): raise the density of each cell just enough that
// its stable step reaches the target,
//   ρ_s = max(ρ, ω²ρ · (Δt_target / (2 f c_ξ))²),   ω²ρ = λ s_vol + μ s_dev + κ(λ+2μ) s_hg  (Irons' bound),
// with f the safety factor and c_ξ = √(1+ξ²) − ξ the bulk-viscosity reduction, then rebuild the lumped nodal
// masses. Recomputed every `mass_scaling_interval` steps from the current tangent moduli, and at once when the
// stable step drops below the target in between (cooling steel stiffens). The thermal capacity is never scaled.
#pragma once

#include "meniscus/model/model.hpp"
#include "meniscus/model/nodal_sink.hpp"

namespace meniscus {

/// Sets every cell's scaled density and deposits each cell's lumped masses ρ_s ∫N_a dV through `masses` (into
/// model.mass) in cell order. The caller first keeps the old masses (model.mass_previous), zeroes model.mass and
/// adds the nodes' own terms (penalty masses), so that each node's sum has the fixed order of core/corner_sum.hpp.
void compute_scaled_masses(Model& model, const NodalSink& masses, double target_dt, double safety_factor,
                           double bulk_viscosity);

/// Added mass arrives at rest: v ← v m_old/m_new node by node (ties are restored by the caller, which can sum
/// their masses over every rank: a tie keeps its total momentum, v = V Σm_old/Σm_new). Keeping v
/// instead would create momentum wherever a moving node gains mass (a cell that has just solidified next to a
/// contracting shell). Removed mass leaves with the node's velocity and takes its own momentum with it, so the
/// node keeps v: a node's speed never grows by rescaling (conserving the node's momentum instead would multiply
/// its kinetic energy by m_old/m_new, 10⁶ when an automatic step shrinks 30-fold, and feed the kinetic energy
/// that made the step shrink). Call once the nodal masses are complete. With a model.reference_velocity (the
/// motion the molds carry the strand with) the added mass arrives moving with it: v ← v_ref + (v − v_ref) m_old/m_new.
void conserve_momentum(Model& model);

/// The factor on a node's velocity when its mass goes from m_old to m_new: m_old/m_new for added mass, 1 for
/// removed mass (it leaves with the node's velocity).
inline double kept_speed_ratio(double m_old, double m_new) { return m_new > m_old ? m_old / m_new : 1.0; }

/// At a mass-scaling pass at time t: model.mean_velocity ← (u − u_at_last_pass)/(t − t_at_last_pass), the mean
/// velocity since the last pass (once there was one), then u_at_last_pass ← u. The energy audit takes the kinetic
/// energy of v minus it: the unsteady motion, which is what scaled masses turn into inertial error (a steady
/// motion has no acceleration).
void update_mean_velocity(Model& model, double t);

}  // namespace meniscus
