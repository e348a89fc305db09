// SPDX-License-Identifier: MIT
// Variable mass scaling (paper §2.2; OpenRadioss `dtnodams`): raise the density of each cell just enough that
// its stable step reaches the target,
//   ρ_s = max(ρ, ω²ρ · (Δt_target / (2 f c_ξ))²),   ω²ρ = λ s_vol + μ s_dev + κ(λ+2μ) s_hg  (Irons' bound),
// with f the safety factor and c_ξ = √(1+ξ²) − ξ the bulk-viscosity reduction, then rebuild the lumped nodal
// masses. Recomputed every `mass_scaling_interval` steps from the current tangent moduli, and at once when the
// stable step drops below the target in between (cooling steel stiffens). The thermal capacity is never scaled.
#pragma once

#include "meniscus/solver/model.hpp"

namespace meniscus {

struct MassScalingReport {
  double physical_mass = 0.0;  ///< kg
  double scaled_mass = 0.0;    ///< kg
  double added_mass_ratio() const { return physical_mass > 0.0 ? (scaled_mass - physical_mass) / physical_mass : 0.0; }
};

MassScalingReport scale_masses(Model& model, double target_dt, double safety_factor, double bulk_viscosity);

}  // namespace meniscus
