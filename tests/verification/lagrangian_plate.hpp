// SPDX-License-Identifier: MIT
// Brute-force check of the Weiner–Boley stress solution: Lagrangian material points march in time through the
// same temperature history, each born stress-free when the front passes it, with a 1-D biaxial radial return
//   σ_trial = σ_n + E' (Δε − α ΔT),  σ_{n+1} = clamp(σ_trial, −σ_Y(T_{n+1}), +σ_Y(T_{n+1})),  E' = E/(1 − ν)
// and the uniform in-plane strain ε_{n+1} chosen each step so that the net force Σ σ_i Δx vanishes. Nothing of the
// similarity solution (b, zones) is used: only the temperature field, the front position and Table I.
#pragma once
#include <vector>

#include "meniscus/verification/weiner_boley.hpp"

namespace meniscus::test {

struct LagrangianPlateResult {
  std::vector<double> x;       ///< material point positions, m (cell centres, spacing Δx)
  std::vector<double> stress;  ///< σ at end_time, Pa
  std::vector<double> strain_history_time;  ///< s, every step
  std::vector<double> strain_history;       ///< ε(t), same length
  long steps = 0;
  long zero_force_iterations = 0;  ///< total, over all steps
};

/// `points` cells across the shell at end_time, `substeps` steps between consecutive births.
LagrangianPlateResult march_lagrangian_plate(const WeinerBoley& reference, double end_time, int points,
                                             int substeps);

}  // namespace meniscus::test
