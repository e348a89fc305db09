// SPDX-License-Identifier: MIT
// Geometry of a block of cells, precomputed once (small strain: the reference configuration never changes).
//
// Reduced integration uses the Flanagan–Belytschko mean gradient b_a = (1/V) ∫ ∇N_a dV (exact by 2-point Gauss),
// which passes the patch test on any quad or hex, plus hourglass vectors γ_k = h_k − (h_k·x_d) b_d.
// Full integration keeps the gradients and weights (w·det J) at the 2^D Gauss points.
//
// Stability data follow Irons' bound ω² ≤ max_e λ_max(K_e)/m_e,min. For an isotropic D = λ m mᵀ + μ D₀,
//   λ_max(K_e) ≤ λ·s_vol + μ·s_dev       (s_vol = V Σ_a|b_a|², s_dev = V λ_max(Bᵀ D₀ B)),
// both divided here by the smallest row-sum lumped weight w_a = ∫ N_a dV, so that for density ρ
//   ω_e² ≤ (λ·s_vol + μ·s_dev + k_hg·s_hg) / ρ.
// For a square quad this bound is exact: ω² = 8(λ+μ)/(ρh²). The conduction bound is ω_th = k·s_th/(ρ c) with
// s_th = λ_max(∫∇N·∇N dV)/w_min (exact for a square: Δt = ρ c h²/(2k), eq. 18 of the paper).
#pragma once
#include <cstdint>
#include <vector>

#include "meniscus/element/element_options.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

struct ElementGeometry {
  int dim = 2;
  int nodes = 4;   ///< per cell
  int points = 1;  ///< integration points per cell (1 reduced, 2^D full)
  int hourglass_modes = 0;
  int cells = 0;

  std::vector<double> volume;         ///< m³ (m² per unit thickness in 2D)
  std::vector<double> lumped_weight;  ///< ∫ N_a dV per cell-node [cell*nodes + a]
  std::vector<double> gradient;       ///< ∂N_a/∂x_d [((cell*points + q)*nodes + a)*dim + d]
  std::vector<double> point_weight;   ///< w_q det J_q [cell*points + q] (sums to volume)
  std::vector<double> hourglass;      ///< γ_{k,a} [(cell*modes + k)*nodes + a] (reduced only)
  std::vector<double> hourglass_scale;  ///< V Σ_a|b_a|² per cell (scales the hourglass stiffness)
  std::vector<double> conduction;     ///< pair conductance −∫ ∇N_a·∇N_b dV, m^(D−2), for a < b in the order
                                      ///< (0,1), (0,2), …, (n−2,n−1) [cell*n(n−1)/2 + pair]
  std::vector<double> stab_vol, stab_dev, stab_hourglass, stab_thermal;  ///< per cell, see above
  std::vector<double> length;         ///< characteristic length (bulk viscosity), m

  /// Index of point q of cell c in the per-point arrays (point_weight, material-point states).
  std::size_t point(int c, int q) const { return static_cast<std::size_t>(c) * points + q; }
  /// ∂N_a/∂x_d at point q of cell c, [a*dim + d].
  const double* gradient_of(int c, int q) const { return gradient.data() + point(c, q) * nodes * dim; }
  /// ∫ N_a dV of the nodes of cell c.
  const double* lumped_weights_of(int c) const { return lumped_weight.data() + static_cast<std::size_t>(c) * nodes; }
  /// γ_{k,a} of hourglass mode k of cell c.
  const double* hourglass_of(int c, int k) const {
    return hourglass.data() + (static_cast<std::size_t>(c) * hourglass_modes + k) * nodes;
  }
  /// The pair conductances of cell c.
  const double* conduction_of(int c) const {
    return conduction.data() + static_cast<std::size_t>(c) * (nodes * (nodes - 1) / 2);
  }
};

/// Irons' bound ω²ρ of cell c (Pa/m²) for the tangent moduli λ, μ and the hourglass coefficient κ: the cell's
/// highest frequency is ω² ≤ this / ρ. The stable step and the mass scaling both take it from here, so that a
/// mass-scaled cell reaches exactly the target step.
inline double irons_bound(const ElementGeometry& g, int c, double lambda, double mu, double hourglass) {
  return lambda * g.stab_vol[c] + mu * g.stab_dev[c] + hourglass * (lambda + 2.0 * mu) * g.stab_hourglass[c];
}

/// Builds the geometry of `cells_to_nodes` (one block). Throws InputError naming the cell (its gmsh tag from
/// `source_ids`) when a Jacobian is not positive at a Gauss point.
ElementGeometry build_element_geometry(const Mesh& mesh, const CellBlock& block, Integration integration);

}  // namespace meniscus
