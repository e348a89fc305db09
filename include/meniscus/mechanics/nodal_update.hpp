// SPDX-License-Identifier: MIT
// The central-difference update of the nodes (Koric, Hibbeler & Thomas 2009, eqs. 20–22):
//
//   a^n = M⁻¹ (P^n − S^n)                                   (lumped, diagonal M; constrained DOFs a = 0)
//   v^{n+½} = v^{n−½} + ½ (Δt^{n−½} + Δt^{n+½}) a^n
//   u^{n+1} = u^n + Δt^{n+½} v^{n+½}
//
// with the constraints that act on accelerations: skew mirror planes (the normal part removed, exact for
// isotropic lumped masses), equal-displacement ties (one acceleration Σf/Σm for the whole set) and the
// out-of-plane strain of generalized plane strain, a single global DOF with a generalized mass chosen so that
// ω_z Δt = f/2 (a quasi-static relaxation of the net out-of-plane force; it carries no physical inertia).
#pragma once
#include <span>

#include "meniscus/model/model.hpp"

namespace meniscus {

/// v += ½(dt_prev + dt) a and u += dt v at every node in one pass, and the same for the out-of-plane strain.
/// Returns the kinetic energy ½ Σ m v² at n+½ of the nodes this rank owns (J; per metre of depth in 2D).
/// Kinematic conditions are applied before: their DOFs have a = 0, so the kick keeps the prescribed velocity.
double kick_and_drift(Model& model, double dt_prev, double dt);

/// The global sums that close the accelerations: per tie its Σ f and Σ m over every rank, and the net
/// out-of-plane force and stiffness of generalized plane strain.
struct ConstraintSums {
  std::span<const double> tie_force, tie_mass;
  double out_of_plane_force = 0.0, out_of_plane_stiffness = 0.0;
};

/// a = f/m (zero where a kinematic condition holds the DOF), projected onto the skew mirror planes, one
/// acceleration per free tie, and the out-of-plane DOF's generalized mass and acceleration for a step `dt`
/// with the safety factor `safety`.
void compute_accelerations(Model& model, const ConstraintSums& sums, double dt, double safety);

}  // namespace meniscus
