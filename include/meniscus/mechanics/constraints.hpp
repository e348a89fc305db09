// SPDX-License-Identifier: MIT
// Kinematic conditions on the velocities at n+½: fixed, prescribed velocity v(t + Δt/2), prescribed
// displacement through v = (u(t + Δt) − u)/Δt (velocities rather than displacements: displacements imposed
// directly gave acceleration spikes in the paper's explicit runs, §4.6), skew mirror planes, and the ties that
// follow a condition on one of their nodes.
#pragma once
#include <vector>

#include "meniscus/model/model.hpp"

namespace meniscus {

/// Sets the constrained velocities for the step from t to t + dt.
void apply_kinematic_bcs(Model& model, double t, double dt);

/// w ← w − Σ (w·q) q at the nodes on skew mirror planes (lumped masses are isotropic, so projecting an
/// acceleration is the constrained solution of M a = f with a·n = 0; the q are orthogonal to the node's fixed
/// axes, so those components stay zero). `w` is a nodal vector (3 per node).
void project_onto_symmetry_planes(const Model& model, std::vector<double>& w);

}  // namespace meniscus
